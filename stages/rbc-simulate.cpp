// rbc-simulate init.h5 -o raw.h5 : runs a case and writes its time series.
#include <chrono>
#include <ctime>
#include <iostream>

#include "io/output_file.hpp"
#include "io/run_files.hpp"
#include "run/simulate.hpp"
#include "run/stage.hpp"

int main(int argc, char** argv) {
  CLI::App app{"Runs a case from its init.h5 and writes the time series (raw.h5)."};
  std::string init, out;
  bool overwrite = false;
  bool quiet = false;
  rbc::run::SimulateOptions options;
  app.add_option("init", init, "init.h5 written by rbc-init")->required();
  app.add_option("-o,--output", out, "raw.h5 to write")->required();
  app.add_option("--strain", options.strain, "run length in strain units (default: run.strain)")
      ->check(CLI::PositiveNumber);
  app.add_option("--output-every", options.output_every,
                 "time-series interval in strain units (default: run.output_every)")
      ->check(CLI::PositiveNumber);
  app.add_option("--target-error", options.target_error,
                 "stop once flux_ratio's relative standard error is at most this (default: "
                 "run.target_error; 0: run the full strain)");
  app.add_option("--min-strain", options.min_strain,
                 "no stop on the target error before this strain (default: run.min_strain)");
  app.add_option("--threads", options.threads, "OpenMP threads")->check(CLI::Range(1, 1024));
  app.add_option("--progress-every", options.progress_every, "seconds between progress lines");
  app.add_flag("--quiet", quiet, "no progress lines");
  app.add_flag("--overwrite", overwrite, "replace an existing output");
  return rbc::run::stage_main("rbc-simulate", argc, argv, app, [&] {
    const rbc::io::CaseHeader header = rbc::io::read_init(init);
    if (quiet) options.progress_every = 0;
    rbc::io::OutputFile output(out, overwrite);
    {
      rbc::io::RawWriter raw(output.partial(), header, rbc::io::provenance(argc, argv));
      const auto wall = std::chrono::steady_clock::now();
      const std::clock_t cpu = std::clock();
      rbc::run::simulate(header, rbc::io::read_initial_nodes(init), options, raw, std::cerr);
      raw.write_cost(std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count(),
                     static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC, options.threads);
      raw.close();
    }
    output.commit();
  });
}
