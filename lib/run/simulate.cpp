#include "run/simulate.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <cmath>

#include "fluid/health.hpp"
#include "observe/channel_flow.hpp"
#include "run/progress.hpp"
#include "suspension/channel.hpp"

namespace rbc::run {

void simulate(const io::CaseHeader& header, const SimulateOptions& options, io::RawWriter& raw,
              std::ostream& log) {
  const units::LatticeParameters& p = header.parameters;
  if (p.cells > 0)
    throw std::invalid_argument(fmt::format(
        "scene has {} cells: this build simulates the cell-free channel only", p.cells));
  const double strain = options.strain.value_or(header.scene.run.strain);
  const double output_every = options.output_every.value_or(header.scene.run.output_every);
  if (!(strain > 0) || !(output_every > 0) || output_every > strain)
    throw std::invalid_argument("run length and output interval must be positive, interval <= length");
  const auto steps = static_cast<std::int64_t>(std::round(strain * p.steps_per_strain));
  const auto interval = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::round(output_every * p.steps_per_strain)));

  omp_set_num_threads(options.threads);
  fluid::Fluid fluid(suspension::channel_config(header.scene, p));
  suspension::start_poiseuille(fluid, p);
  Progress progress(log, steps, p.steps_per_strain, static_cast<double>(p.nx) * p.ny,
                    options.progress_every > 0 ? options.progress_every : 1e300);

  const auto record = [&](std::int64_t step) {
    observe::ChannelFlowSample s = observe::sample_channel_flow(fluid);
    const double t = static_cast<double>(step) / p.steps_per_strain;
    if (const auto bad = fluid::find_bad_population(fluid))
      throw RunFailure(fmt::format("step {} (strain {:.4g}): {}", step, t, *bad));
    if (s.max_mach > runaway_mach)
      throw RunFailure(fmt::format("step {} (strain {:.4g}): Mach number {:.3g} exceeds {}: the "
                                   "flow ran away (lower flow.reynolds)",
                                   step, t, s.max_mach, runaway_mach));
    raw.append({static_cast<double>(step), t, s.mean_velocity, s.mass, s.max_mach,
                std::move(s.velocity)});
  };

  record(0);
  for (std::int64_t step = 1; step <= steps; ++step) {
    fluid.step();
    if (step % interval == 0) record(step);
    progress.update(step);
  }
}

}  // namespace rbc::run
