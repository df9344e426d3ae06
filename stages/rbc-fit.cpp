// rbc-fit KIND INPUTS... -o fits/NAME.json : the seed's fitted optima with standard errors
// (lib/fit/optima.hpp, lib/fit/table_one.hpp).
//   hematocrit  avg.json files           -> optimal hematocrit phi* and max Qc/Q0 per group
//               (and scene.toml files: runs still to finish, whose groups are left out)
//   adhesion    one hematocrit fit       -> optimal adhesion eps_bar* per (Ca, lambda)
//   viscosity   avg.json files           -> eps_bar of minimal [eta] per (Ca, lambda, phi)
//   table1      the seed's Table 1 (TOML) -> eps_bar against the measured adhesion energy
//   tradeoff    avg.json of study tradeoff -> each numerical knob's effect and cost
//               (lib/fit/tradeoff.hpp; --table also writes it as Markdown)
//   profile-choice  avg.json of study profile-choice (and --failed runs' reasons) -> each
//               candidate's numerics against the finest, as Markdown in -o
//               (lib/fit/profile_choice.hpp); the numerics are read from scene.toml beside each
#include <toml++/toml.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>

#include "fit/optima.hpp"
#include "fit/profile_choice.hpp"
#include "fit/profile_choice_table.hpp"
#include "fit/table_one.hpp"
#include "fit/tradeoff.hpp"
#include "fit/tradeoff_table.hpp"
#include "io/json_file.hpp"
#include "io/output_file.hpp"
#include "io/provenance.hpp"
#include "results/average_file.hpp"
#include "results/optimum_fit_file.hpp"
#include "results/table_one_file.hpp"
#include "results/tradeoff_file.hpp"
#include "run/pending_runs.hpp"
#include "run/stage.hpp"
#include "units/scene.hpp"

namespace {


rbc::results::TableOneFit table_one(const std::string& path, double tolerance) {
  toml::table t;
  try {
    t = toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw std::invalid_argument(path + ": " + std::string(e.description()));
  }
  std::vector<rbc::fit::TableOneRow> rows;
  const toml::array* list = t["row"].as_array();
  if (!list) throw std::invalid_argument(path + ": no [[row]] entries");
  for (const auto& row : *list) {
    const toml::table* r = row.as_table();
    const auto number = [&](const char* key) {
      const auto v = r ? (*r)[key].value<double>() : std::nullopt;
      if (!v) throw std::invalid_argument(path + ": a row lacks the number " + key);
      return *v;
    };
    rows.push_back({number("fibrinogen_mg_ml"), number("energy_uJ_m2"), number("eps_bar")});
  }
  const auto radius = t["radius_um"].value<double>();
  if (!radius) throw std::invalid_argument(path + ": no radius_um");
  return rbc::fit::table_one_fit(rows, *radius, tolerance);
}

// A run of the profile choice from its case directory: the point and numerics from its scene,
// the rest from its avg.json or, for a run that stopped, the reason it left.
rbc::fit::ChoiceRun choice_run(const std::filesystem::path& file, const rbc::results::Average* avg) {
  const std::filesystem::path dir = file.parent_path();
  const rbc::units::Scene s = rbc::units::read_scene_file((dir / "scene.toml").string());
  rbc::fit::ChoiceRun r;
  r.name = dir.filename().string();
  r.point = {s.flow.capillary, s.cells.viscosity_contrast, s.adhesion.energy, s.cells.hematocrit, s.cells.seed};
  r.numerics = {s.numerics.radius_lattice, s.flow.reynolds, s.numerics.tau_out, s.numerics.stretching,
                s.numerics.area, s.numerics.collision, s.numerics.kernel, s.channel.length};
  if (!avg) {
    std::ifstream in(file);
    std::string reason;
    std::getline(in, reason);
    if (reason.empty()) throw std::invalid_argument(file.string() + ": empty (a failed run's reason was expected)");
    r.failure = reason;
    return r;
  }
  const auto estimate = [&](const std::optional<rbc::results::Estimate>& e, const char* key) {
    if (!e) throw std::invalid_argument(file.string() + ": no " + key);
    return rbc::analysis::Estimate{e->mean, e->stderr_};
  };
  r.flux_ratio = estimate(avg->flux_ratio, "flux_ratio");
  r.viscosity = estimate(avg->normalized_viscosity, "normalized_viscosity");
  r.strain = avg->strain;
  if (!avg->cost) throw std::invalid_argument(file.string() + ": no recorded cost (rerun it)");
  r.cpu_seconds = avg->cost->cpu_seconds;
  r.area_drift = avg->quality.area_drift;
  r.perimeter_drift = avg->quality.perimeter_drift;
  r.max_mach = avg->quality.max_mach;
  return r;
}

std::string profile_choice(const std::vector<std::string>& averages, const std::vector<std::string>& failed,
                           const rbc::fit::Tolerances& tolerances, const std::optional<rbc::fit::Numerics>& baseline) {
  std::vector<rbc::fit::ChoiceRun> runs;
  const std::vector<rbc::results::Average> avg = rbc::results::read_averages(averages);
  for (std::size_t k = 0; k < averages.size(); ++k) runs.push_back(choice_run(averages[k], &avg[k]));
  for (const std::string& f : failed) runs.push_back(choice_run(f, nullptr));
  return rbc::fit::profile_choice_markdown(rbc::fit::compare_candidates(runs, tolerances, baseline));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fits the seed's optima (optimal hematocrit, adhesion, minimal viscosity) and its Table 1."};
  std::string kind, out, table;
  std::vector<std::string> inputs;
  double tolerance = 0.1;
  bool overwrite = false;
  app.add_option("kind", kind, "hematocrit | adhesion | viscosity | table1 | tradeoff | profile-choice")
      ->required()
      ->check(CLI::IsMember({"hematocrit", "adhesion", "viscosity", "table1", "tradeoff", "profile-choice"}));
  app.add_option("inputs", inputs, "avg.json files (hematocrit, viscosity; with the scene.toml of runs still to "
                                   "finish, make verdicts: the groups they would complete are left out), one "
                                   "hematocrit fit (adhesion) or the table's TOML file (table1)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("-o,--output", out, "fit JSON to write (profile-choice: its Markdown table)")->required();
  std::vector<std::string> failed;
  app.add_option("--failed", failed, "profile-choice: raw.h5.failed files of the runs that stopped")
      ->check(CLI::ExistingFile);
  rbc::fit::Tolerances tolerances;
  app.add_option("--flux-tolerance", tolerances.flux_ratio, "profile-choice: relative change of Qc/Q0 allowed")
      ->capture_default_str()->check(CLI::PositiveNumber);
  app.add_option("--viscosity-tolerance", tolerances.viscosity, "profile-choice: relative change of [eta] allowed")
      ->capture_default_str()->check(CLI::PositiveNumber);
  std::vector<double> baseline_knobs;
  app.add_option("--baseline", baseline_knobs, "profile-choice: R0 Re tau_out of the numerics costs are also "
                 "stated against (default membrane, TRT, peskin4, L/W 4)")->expected(3);
  app.add_option("--tolerance", tolerance, "table1: relative residual that flags a row")
      ->check(CLI::PositiveNumber);
  app.add_option("--table", table, "tradeoff: also write the Markdown table here");
  app.add_flag("--overwrite", overwrite, "replace an existing output");
  return rbc::run::stage_main("rbc-fit", argc, argv, app, [&] {
    if (kind == "profile-choice") {
      std::optional<rbc::fit::Numerics> baseline;
      if (!baseline_knobs.empty()) {
        const rbc::units::Scene defaults;
        baseline = rbc::fit::Numerics{baseline_knobs[0], baseline_knobs[1], baseline_knobs[2],
                                      defaults.numerics.stretching, defaults.numerics.area,
                                      defaults.numerics.collision, defaults.numerics.kernel, defaults.channel.length};
      }
      const std::string md = profile_choice(inputs, failed, tolerances, baseline);
      rbc::io::OutputFile output(out, overwrite);
      std::ofstream(output.partial()) << md;
      output.commit();
      return;
    }
    if ((kind == "adhesion" || kind == "table1") && inputs.size() != 1)
      throw std::invalid_argument("rbc-fit " + kind + " takes exactly one input");
    if (!table.empty() && kind != "tradeoff") throw std::invalid_argument("--table is for rbc-fit tradeoff");
    const rbc::io::Provenance p = rbc::io::provenance(argc, argv);
    nlohmann::json fit;
    if (kind == "hematocrit" || kind == "viscosity" || kind == "adhesion") {
      using rbc::results::OptimumKind;
      const rbc::run::RunInputs runs = kind == "adhesion" ? rbc::run::RunInputs{} : rbc::run::read_run_inputs(inputs);
      rbc::results::OptimumFit optimum =
          kind == "hematocrit" ? rbc::fit::optimal_hematocrit(runs.finished, runs.pending)
          : kind == "viscosity"
              ? rbc::fit::minimal_viscosity(runs.finished, runs.pending)
              : rbc::fit::optimal_adhesion(rbc::results::read_optimum_fit(inputs.front(), OptimumKind::optimal_hematocrit));
      optimum.inputs = inputs;
      optimum.provenance = {p.version, p.command, p.date};
      fit = rbc::results::to_json(optimum);
    } else {
      if (kind == "table1") fit = rbc::results::to_json(table_one(inputs.front(), tolerance));
      if (kind == "tradeoff") fit = rbc::results::to_json(rbc::fit::tradeoff(rbc::results::read_averages(inputs)));
      fit["inputs"] = inputs;
      fit["provenance"] = {{"version", p.version}, {"command", p.command}, {"date", p.date}};
    }
    rbc::io::OutputFile output(out, overwrite);
    std::ofstream(output.partial()) << fit.dump(1) << "\n";
    if (!table.empty()) {
      rbc::io::OutputFile markdown(table, overwrite);
      std::ofstream(markdown.partial()) << rbc::fit::tradeoff_markdown(rbc::results::tradeoff_from_json(fit, out));
      markdown.commit();
    }
    output.commit();
  });
}
