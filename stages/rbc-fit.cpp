// rbc-fit KIND INPUTS... -o fits/NAME.json : the seed's fitted optima with standard errors
// (lib/fit/optima.hpp, lib/fit/table_one.hpp).
//   hematocrit  avg.json files           -> optimal hematocrit phi* and max Qc/Q0 per group
//   adhesion    one hematocrit fit       -> optimal adhesion eps_bar* per (Ca, lambda)
//   viscosity   avg.json files           -> eps_bar of minimal [eta] per (Ca, lambda, phi)
//   table1      the seed's Table 1 (TOML) -> eps_bar against the measured adhesion energy
//   tradeoff    avg.json of study tradeoff -> each numerical knob's effect and cost
//               (lib/fit/tradeoff.hpp; --table also writes it as Markdown)
#include <toml++/toml.h>

#include <fstream>
#include <sstream>

#include "fit/optima.hpp"
#include "fit/table_one.hpp"
#include "fit/tradeoff.hpp"
#include "io/json_file.hpp"
#include "io/output_file.hpp"
#include "io/provenance.hpp"
#include "run/average.hpp"
#include "run/stage.hpp"

namespace {


nlohmann::json table_one(const std::string& path, double tolerance) {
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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Fits the seed's optima (optimal hematocrit, adhesion, minimal viscosity) and its Table 1."};
  std::string kind, out, table;
  std::vector<std::string> inputs;
  double tolerance = 0.1;
  bool overwrite = false;
  app.add_option("kind", kind, "hematocrit | adhesion | viscosity | table1 | tradeoff")
      ->required()
      ->check(CLI::IsMember({"hematocrit", "adhesion", "viscosity", "table1", "tradeoff"}));
  app.add_option("inputs", inputs, "avg.json files (hematocrit, viscosity), one hematocrit fit "
                                   "(adhesion) or the table's TOML file (table1)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("-o,--output", out, "fit JSON to write")->required();
  app.add_option("--tolerance", tolerance, "table1: relative residual that flags a row")
      ->check(CLI::PositiveNumber);
  app.add_option("--table", table, "tradeoff: also write the Markdown table here");
  app.add_flag("--overwrite", overwrite, "replace an existing output");
  return rbc::run::stage_main("rbc-fit", argc, argv, app, [&] {
    if ((kind == "adhesion" || kind == "table1") && inputs.size() != 1)
      throw std::invalid_argument("rbc-fit " + kind + " takes exactly one input");
    nlohmann::json fit;
    if (kind == "hematocrit") fit = rbc::fit::optimal_hematocrit(rbc::run::read_averages(inputs));
    if (kind == "viscosity") fit = rbc::fit::minimal_viscosity(rbc::run::read_averages(inputs));
    if (kind == "adhesion") fit = rbc::fit::optimal_adhesion(rbc::io::read_json_file(inputs.front()));
    if (kind == "table1") fit = table_one(inputs.front(), tolerance);
    if (kind == "tradeoff") fit = rbc::fit::tradeoff(rbc::run::read_averages(inputs));
    if (!table.empty() && kind != "tradeoff") throw std::invalid_argument("--table is for rbc-fit tradeoff");
    const rbc::io::Provenance p = rbc::io::provenance(argc, argv);
    fit["inputs"] = inputs;
    fit["provenance"] = {{"version", p.version}, {"command", p.command}, {"date", p.date}};
    rbc::io::OutputFile output(out, overwrite);
    std::ofstream(output.partial()) << fit.dump(1) << "\n";
    if (!table.empty()) {
      rbc::io::OutputFile markdown(table, overwrite);
      std::ofstream(markdown.partial()) << rbc::fit::tradeoff_markdown(fit);
      markdown.commit();
    }
    output.commit();
  });
}
