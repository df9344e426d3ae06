// rbc-average raw.h5 -o avg.json : steady-state time averages with standard errors.
#include "io/archive.hpp"
#include "io/run_files.hpp"
#include "results/average_file.hpp"
#include "run/average.hpp"
#include "run/stage.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Time-averages a run over its steady state (avg.json)."};
  std::string raw, out;
  bool overwrite = false;
  rbc::run::AverageOptions options;
  app.add_option("raw", raw, "raw.h5 written by rbc-simulate")->required();
  app.add_option("-o,--output", out, "avg.json to write")->required();
  app.add_option("--steady-from", options.steady_from,
                 "start of the steady state in strain units (default: detected by MSER-5)")
      ->check(rbc::run::finite_non_negative);
  app.add_flag("--overwrite", overwrite, "replace an existing output");
  return rbc::run::stage_main("rbc-average", argc, argv, app, [&] {
    const rbc::io::RawSeries series = rbc::io::read_raw(raw);
    rbc::results::Average avg = rbc::run::average(series, options);
    avg.provenance = {rbc::io::results_version, series.simulated_by, rbc::io::code_version(),
                      rbc::io::scene_digest(series.header.scene_text)};
    rbc::results::write_average(avg, out, overwrite);
  });
}
