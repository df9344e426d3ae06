// rbc-validate --flux-fit F ... -o figures/validation.md : the seed's ten claims judged on our
// fits and averages (lib/claims/claims.hpp), written as a Markdown table; prints how they fell.
#include <algorithm>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

#include "claims/claims.hpp"
#include "io/json_file.hpp"
#include "io/output_file.hpp"
#include "results/average_file.hpp"
#include "results/optimum_fit_file.hpp"
#include "results/seed_ask_file.hpp"
#include "run/pending_runs.hpp"
#include "run/stage.hpp"
#include "study/profile_accuracy.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Judges the seed's ten claims on fits and averages (docs/analysis.md, the claims judge)."};
  std::string flux_fit, adhesion_fit, viscosity_fit, lambda10_fit, profile = "quick", accuracy, criteria, title, out, asks_out;
  std::vector<std::string> flux_runs, lambda10_runs, dense_runs, capillary_runs;
  std::vector<int> only;
  bool overwrite = false;
  app.add_option("--flux-fit", flux_fit, "rbc-fit hematocrit of study flux-hematocrit")->check(CLI::ExistingFile);
  app.add_option("--adhesion-fit", adhesion_fit, "rbc-fit adhesion of that fit")->check(CLI::ExistingFile);
  app.add_option("--viscosity-fit", viscosity_fit, "rbc-fit viscosity of flux-hematocrit")->check(CLI::ExistingFile);
  app.add_option("--lambda10-fit", lambda10_fit, "rbc-fit hematocrit of flux-hematocrit-lambda10")->check(CLI::ExistingFile);
  // Each run option takes avg.json files and, under make verdicts, the scene.toml of the runs
  // still to finish (run/pending_runs.hpp).
  app.add_option("--flux-runs", flux_runs, "avg.json of flux-hematocrit (and scene.toml of its runs still to finish)")->check(CLI::ExistingFile);
  app.add_option("--lambda10-runs", lambda10_runs, "avg.json of flux-hematocrit-lambda10 (and scenes still to finish)")->check(CLI::ExistingFile);
  app.add_option("--dense-runs", dense_runs, "avg.json of concentration-dense, its replicas pooled (and scenes still to finish)")->check(CLI::ExistingFile);
  app.add_option("--capillary-runs", capillary_runs, "avg.json of viscosity-capillary (and scenes still to finish)")->check(CLI::ExistingFile);
  app.add_option("--profile", profile, "profile name, for the report");
  app.add_option("--criteria", criteria, "the criteria file: the seed's numbers and the constants the claims are judged by (study/seed/claims.toml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--accuracy", accuracy, "the profile file whose measured resolution bias ([accuracy]) the verdicts allow for")
      ->check(CLI::ExistingFile);
  app.add_option("--claims", only, "check only these claims (e.g. --claims 1 2 3; default: all ten)")
      ->check(CLI::Range(1, 10));
  app.add_option("--title", title, "heading of the table (default: the seed's claims at the profile)");
  app.add_option("-o,--output", out, "Markdown table to write")->required();
  app.add_option("--asks", asks_out,
                 "also write the seeds the verdicts ask of their points, where more would show what they turn on (make top-up grants them)");
  app.add_flag("--overwrite", overwrite, "replace an existing output");
  return rbc::run::stage_main("rbc-validate", argc, argv, app, [&] {
    // The outputs refused (existing, or no such directory) before any input is read.
    rbc::io::OutputFile output(out, overwrite);
    std::optional<rbc::io::OutputFile> asks;
    if (!asks_out.empty()) asks.emplace(asks_out, overwrite);
    // An option not given is an empty fit: its claims come out "not resolved". A file given
    // must be the rbc-fit output its option names.
    using rbc::results::OptimumKind;
    const auto fit = [](const std::string& path, OptimumKind kind) {
      return path.empty() ? rbc::results::OptimumFit{kind, {}, {}, {}, {}, {}} : rbc::results::read_optimum_fit(path, kind);
    };
    rbc::claims::Evidence e;
    e.flux_fit = fit(flux_fit, OptimumKind::optimal_hematocrit);
    e.adhesion_fit = fit(adhesion_fit, OptimumKind::optimal_adhesion);
    e.viscosity_fit = fit(viscosity_fit, OptimumKind::minimal_viscosity);
    e.lambda10_fit = fit(lambda10_fit, OptimumKind::optimal_hematocrit);
    const auto runs = [](const std::vector<std::string>& paths, std::vector<rbc::results::Average>& finished,
                         std::vector<rbc::results::Average>& pending) {
      rbc::run::RunInputs in = rbc::run::read_run_inputs(paths);
      finished = std::move(in.finished);
      pending = std::move(in.pending);
    };
    runs(flux_runs, e.flux_runs, e.flux_pending);
    runs(lambda10_runs, e.lambda10_runs, e.lambda10_pending);
    runs(dense_runs, e.dense_runs, e.dense_pending);
    runs(capillary_runs, e.capillary_runs, e.capillary_pending);
    e.bias = accuracy.empty() ? rbc::analysis::ResolutionBias{} : rbc::study::read_resolution_bias(accuracy);
    e.criteria = rbc::claims::read_criteria(criteria);
    std::vector<rbc::claims::Verdict> verdicts = rbc::claims::check_claims(e);
    if (!only.empty())
      std::erase_if(verdicts, [&](const auto& v) { return std::find(only.begin(), only.end(), v.claim) == only.end(); });
    const std::string md = rbc::claims::markdown(verdicts, profile, e.bias, e.criteria, title);
    std::ofstream(output.partial()) << md;
    const std::vector<rbc::results::SeedAsk> asked = rbc::claims::seed_asks(verdicts);
    if (asks) {
      std::ofstream(asks->partial()) << rbc::results::to_json(asked).dump(2) << "\n";
      asks->commit();
    }
    output.commit();
    // One line: where the table went and how the verdicts fell.
    std::map<std::string, int> tally;
    for (const auto& v : verdicts) ++tally[v.verdict()];
    std::string counts;
    for (const auto& [verdict, n] : tally) counts += (counts.empty() ? "" : ", ") + std::to_string(n) + " " + verdict;
    std::cout << out << ": " << counts;
    if (!asks_out.empty() && !asked.empty()) std::cout << "; more seeds asked of " << asked.size() << " points (" << asks_out << ", make top-up)";
    std::cout << "\n";
  });
}
