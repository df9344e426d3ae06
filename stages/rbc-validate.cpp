// rbc-validate --flux-fit F ... -o figures/validation.md : the seed's ten claims checked against
// our fits and averages (lib/claims/claims.hpp), written as a Markdown table and printed.
#include <fstream>
#include <iostream>

#include "claims/claims.hpp"
#include "io/output_file.hpp"
#include "run/average.hpp"
#include "run/stage.hpp"

namespace {

nlohmann::json read_json(const std::string& path) {
  if (path.empty()) return nullptr;
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw std::invalid_argument(path + ": not JSON (" + e.what() + ")");
  }
}

std::vector<nlohmann::json> read_averages(const std::vector<std::string>& paths) {
  std::vector<nlohmann::json> all;
  for (const auto& p : paths) {
    all.push_back(read_json(p));
    rbc::run::check_average(all.back(), p);
  }
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Checks the seed's claims (DESIGN.md sec. 6) against fits and averages."};
  std::string flux_fit, adhesion_fit, viscosity_fit, lambda10_fit, profile = "quick", out;
  std::vector<std::string> flux_runs, lambda10_runs, dense_runs;
  bool overwrite = false;
  app.add_option("--flux-fit", flux_fit, "rbc-fit hematocrit of study flux-hematocrit")->check(CLI::ExistingFile);
  app.add_option("--adhesion-fit", adhesion_fit, "rbc-fit adhesion of that fit")->check(CLI::ExistingFile);
  app.add_option("--viscosity-fit", viscosity_fit, "rbc-fit viscosity of flux-hematocrit")->check(CLI::ExistingFile);
  app.add_option("--lambda10-fit", lambda10_fit, "rbc-fit hematocrit of flux-hematocrit-lambda10")->check(CLI::ExistingFile);
  app.add_option("--flux-runs", flux_runs, "avg.json of flux-hematocrit")->check(CLI::ExistingFile);
  app.add_option("--lambda10-runs", lambda10_runs, "avg.json of flux-hematocrit-lambda10")->check(CLI::ExistingFile);
  app.add_option("--dense-runs", dense_runs, "avg.json of snapshots-dense")->check(CLI::ExistingFile);
  app.add_option("--profile", profile, "profile name, for the report");
  app.add_option("-o,--output", out, "Markdown table to write")->required();
  app.add_flag("--overwrite", overwrite, "replace an existing output");
  return rbc::run::stage_main("rbc-validate", argc, argv, app, [&] {
    rbc::claims::Evidence e{read_json(flux_fit),          read_json(adhesion_fit),
                            read_json(viscosity_fit),     read_json(lambda10_fit),
                            read_averages(flux_runs),     read_averages(lambda10_runs),
                            read_averages(dense_runs)};
    const std::string md = rbc::claims::markdown(rbc::claims::check_claims(e), profile);
    rbc::io::OutputFile output(out, overwrite);
    std::ofstream(output.partial()) << md;
    output.commit();
    std::cout << md;
  });
}
