// rbc-simulate init.h5 -o raw.h5 : runs a case and writes its time series. Checkpoints go to
// raw.h5.checkpoint (written aside and renamed) every --checkpoint-every strain units and on
// SIGTERM, SIGUSR1 or SIGINT (a batch system's time limit, Ctrl-C), after which the run exits
// with status 75; `--resume` goes on from it, giving the raw.h5 of a run that never stopped.
// Beside raw.h5 goes raw.xdmf, which opens the fields and membranes in ParaView (io/xdmf.hpp).
// A run that stops on a guard leaves its one-line reason in raw.h5.failed (a result too: the
// profile choice reads where numerics break); a later success removes it.
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>

#include "io/checkpoint.hpp"
#include "io/output_file.hpp"
#include "io/run_files.hpp"
#include "io/xdmf.hpp"
#include "run/simulate.hpp"
#include "run/stage.hpp"

namespace {
volatile std::sig_atomic_t stop_requested = 0;
extern "C" void request_stop(int) { stop_requested = 1; }
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Runs a case from its init.h5 and writes the time series (raw.h5)."};
  std::string init, out;
  bool overwrite = false;
  bool quiet = false;
  bool resume = false;
  rbc::run::SimulateOptions options;
  rbc::run::Checkpointing checkpoints;
  checkpoints.every = 5.0;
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
  app.add_option("--label", options.label, "name of the run in its progress lines (default: the output's folder)");
  app.add_option("--checkpoint-every", checkpoints.every,
                 "strain units between checkpoints in <output>.checkpoint (0: only on a signal)")
      ->capture_default_str()
      ->check(rbc::run::finite_non_negative);
  app.add_flag("--resume", resume,
               "go on from <output>.checkpoint if it is of this case (else start afresh)");
  app.add_flag("--quiet", quiet, "no progress lines, no closing timing line");
  app.add_flag("--overwrite", overwrite, "replace an existing output or checkpoint");
  return rbc::run::stage_main("rbc-simulate", argc, argv, app, [&] {
    namespace fs = std::filesystem;
    const rbc::io::CaseHeader header = rbc::io::read_init(init);
    const std::vector<rbc::membrane::Vec2> nodes = rbc::io::read_initial_nodes(init);
    if (quiet) options.progress_every = 0;
    if (options.label.empty()) options.label = fs::path(out).parent_path().filename().string();
    rbc::io::OutputFile output(out, overwrite);
    rbc::io::OutputFile sidecar(fs::path(out).replace_extension(".xdmf").string(), overwrite);
    const std::string checkpoint = out + ".checkpoint";
    std::optional<rbc::io::CheckpointFile> resumed;
    if (fs::exists(checkpoint)) {
      if (!resume && !overwrite)
        throw std::invalid_argument(checkpoint + ": an unfinished run's checkpoint exists "
                                    "(--resume to go on from it, --overwrite to start afresh)");
      if (resume) {
        resumed = rbc::io::read_checkpoint(checkpoint);
        if (resumed->series.header.scene_text != header.scene_text ||
            resumed->checkpoint.initial_nodes != rbc::io::digest(nodes)) {
          std::cerr << checkpoint << " is of another scene or other initial cells: starting afresh\n";
          resumed.reset();
        }
      }
      if (!resumed) fs::remove(checkpoint);
    }
    const rbc::io::Provenance provenance = rbc::io::provenance(argc, argv);
    checkpoints.save = [&](const rbc::io::RawSeries& series, const rbc::io::Checkpoint& state) {
      rbc::io::OutputFile file(checkpoint, true);
      rbc::io::write_checkpoint(file.partial(), series, state, provenance);
      file.commit();
    };
    checkpoints.stop = &stop_requested;
    for (const int s : {SIGTERM, SIGUSR1, SIGINT}) std::signal(s, request_stop);
    const std::string failed = out + ".failed";
    fs::remove(failed);
    const rbc::io::RawSeries series = [&] {
      try {
        return rbc::run::simulate(header, nodes, options, checkpoints, resumed ? &*resumed : nullptr, std::cerr);
      } catch (const rbc::run::RunFailure& e) {
        std::ofstream(failed) << e.what() << "\n";
        throw;
      }
    }();
    rbc::io::write_raw(output.partial(), series, provenance);
    if (!(std::ofstream(sidecar.partial()) << rbc::io::xdmf_text(series, fs::path(out).filename().string())))
      throw std::runtime_error(sidecar.partial() + ": cannot write");
    output.commit();
    sidecar.commit();
    fs::remove(checkpoint);
  });
}
