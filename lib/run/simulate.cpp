#include "run/simulate.hpp"

#include <fmt/format.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <ctime>

#include "fluid/health.hpp"
#include "observe/cell_sample.hpp"
#include "observe/channel_flow.hpp"
#include "observe/field_snapshot.hpp"
#include "observe/profile_average.hpp"
#include "run/average.hpp"
#include "run/progress.hpp"
#include "suspension/channel.hpp"
#include "suspension/suspension.hpp"

namespace rbc::run {

io::RawSeries simulate(const io::CaseHeader& header,
                       const std::vector<membrane::Vec2>& initial_nodes,
                       const SimulateOptions& options, const Checkpointing& checkpoints,
                       const io::CheckpointFile* resume, std::ostream& log) {
  const auto wall_start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  const units::LatticeParameters& p = header.parameters;
  const double strain = options.strain.value_or(header.scene.run.strain);
  const double output_every = options.output_every.value_or(header.scene.run.output_every);
  if (!(strain > 0) || !(output_every > 0) || output_every > strain)
    throw std::invalid_argument("run length and output interval must be positive, interval <= length");
  const double target = options.target_error.value_or(header.scene.run.target_error);
  const double min_strain = options.min_strain.value_or(header.scene.run.min_strain);
  if (!(target >= 0 && target < 1) || !(min_strain >= 0))
    throw std::invalid_argument("target error must lie in [0, 1) and the minimum strain be >= 0");
  if (target > 0 && (p.cells == 0 || header.scene.flow.kind != "channel"))
    throw std::invalid_argument("a target error needs cells in the channel flow (it stops on the error of flux_ratio)");
  const auto steps = static_cast<std::int64_t>(std::round(strain * p.steps_per_strain));
  const auto interval = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::round(output_every * p.steps_per_strain)));
  if (!(checkpoints.every >= 0) || (checkpoints.every > 0 && !checkpoints.save))
    throw std::invalid_argument("checkpoint interval must be >= 0 (0: none), with somewhere to save");
  const std::int64_t checkpoint_interval =
      checkpoints.every > 0 ? std::max<std::int64_t>(1, static_cast<std::int64_t>(std::round(
                                                           checkpoints.every * p.steps_per_strain)))
                            : 0;
  const std::string initial_digest = io::digest(initial_nodes);
  if (resume) {
    const io::Checkpoint& c = resume->checkpoint;
    if (resume->series.header.scene_text != header.scene_text || c.initial_nodes != initial_digest)
      throw std::invalid_argument("the checkpoint is of another scene or other initial cells");
    if (c.output_interval != interval)
      throw std::invalid_argument(fmt::format(
          "the checkpoint was written with an output interval of {} steps, this run has {}: "
          "resume with the same --output-every",
          c.output_interval, interval));
    if (c.step > steps)
      throw std::invalid_argument(fmt::format(
          "the checkpoint (step {}) lies past this run's end (step {})", c.step, steps));
  }

  omp_set_num_threads(options.threads);
  suspension::Suspension suspension(
      suspension::channel_config(header.scene, p),
      suspension::Cells(p.nodes_per_cell, initial_nodes),
      suspension::coupling_config(header.scene, p));
  suspension::start_flow(suspension.fluid(), header.scene, p);
  const fluid::Fluid& fluid = suspension.fluid();
  const bool with_cells = p.cells > 0;
  const std::int64_t first_step = resume ? resume->checkpoint.step : 0;
  Progress progress(log, steps, p.steps_per_strain, static_cast<double>(p.nx) * p.ny,
                    options.progress_every > 0 ? options.progress_every : 1e300, first_step);
  io::RawSeries raw;
  raw.header = header;

  // Profiles and the flux are means over each output interval, sampled ten times in it.
  const std::int64_t profile_every = std::max<std::int64_t>(1, interval / profile_samples);
  observe::ProfileAverage profiles;
  observe::CellSample previous;
  std::vector<double> fluxes, cell_velocities;  // per row, for the stopping rule
  const auto where = [&](std::int64_t step) {
    return fmt::format("step {} (strain {:.4g})", step, static_cast<double>(step) / p.steps_per_strain);
  };
  const auto record = [&](std::int64_t step) {
    observe::ChannelFlowSample s = observe::sample_channel_flow(fluid);
    if (const auto bad = fluid::find_bad_population(fluid))
      throw RunFailure(fmt::format("{}: {}", where(step), *bad));
    if (s.max_mach > runaway_mach)
      throw RunFailure(fmt::format("{}: Mach number {:.3g} exceeds {}: the flow ran away (lower "
                                   "flow.reynolds)",
                                   where(step), s.max_mach, runaway_mach));
    observe::Profiles mean = profiles.take();
    double flux = 0.0;
    for (const double u : mean.velocity) flux += u / static_cast<double>(mean.velocity.size());
    io::SeriesRow row{static_cast<double>(step), static_cast<double>(step) / p.steps_per_strain,
                      flux, s.mass, s.max_mach, std::move(mean.velocity), {}};
    if (with_cells) {
      row.cells = observe::sample_cells(suspension, previous);
      row.cells.concentration_profile = std::move(mean.concentration);
      const suspension::ShapeDrift d = suspension.shape_drift();
      if (d.area > suspension::max_area_drift)
        throw RunFailure(fmt::format("{}: cell {} lost {:.3g} % of its area (limit {} %): raise "
                                     "numerics.area or the resolution, or, if it happened within "
                                     "a few hundred steps, lower flow.reynolds (membrane too "
                                     "stiff for the explicit coupling)",
                                     where(step), d.worst_area_cell, 100 * d.area,
                                     100 * suspension::max_area_drift));
      if (d.perimeter > suspension::max_perimeter_drift)
        throw RunFailure(fmt::format("{}: cell {} perimeter drifted {:.3g} % (limit {} %): raise "
                                     "numerics.stretching or the resolution",
                                     where(step), d.worst_perimeter_cell, 100 * d.perimeter,
                                     100 * suspension::max_perimeter_drift));
      previous = row.cells;
      fluxes.push_back(row.mean_velocity);
      double v = 0.0;
      for (const double vx : row.cells.vx) v += vx / static_cast<double>(row.cells.vx.size());
      cell_velocities.push_back(v);
    }
    raw.append(row);
  };
  const auto snapshot = [&](std::int64_t step) {
    if (with_cells) raw.append_snapshot(static_cast<double>(step) / p.steps_per_strain,
                                        suspension.cells().nodes());
  };
  const auto fields = [&](std::int64_t step) {
    if (p.field_interval > 0)
      raw.append_fields(static_cast<double>(step) / p.steps_per_strain, observe::field_snapshot(suspension));
  };
  // The final state, always (the snapshot figures and the stream function use the last one).
  const auto final_state = [&](std::int64_t step) {
    if (step % p.snapshot_interval != 0) snapshot(step);
    if (p.field_interval > 0 && step % p.field_interval != 0) fields(step);
  };
  double wall_before = 0, cpu_before = 0;  // spent in earlier sessions of a resumed run
  const auto spent_wall = [&] {
    return wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  };
  const auto spent_cpu = [&] {
    return cpu_before + static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  };
  const auto save = [&](std::int64_t step) {
    checkpoints.save(raw, io::Checkpoint{step, interval, initial_digest, suspension.state(),
                                         profiles.sums(), previous, fluxes, cell_velocities,
                                         spent_wall(), spent_cpu()});
  };
  const auto finished = [&] {
    if (const suspension::StepTimes& t = suspension.step_times(); t.steps > 0) {
      const double us = 1e6 / static_cast<double>(t.steps);
      log << fmt::format(
          "time per step: forces {:.1f} us, stencils {:.1f}, spreading {:.1f}, fluid {:.1f}, "
          "interpolation {:.1f}, interior {:.1f} (mean of {} steps)\n",
          t.forces * us, t.stencils * us, t.spreading * us, t.fluid * us, t.interpolation * us,
          t.interior * us, t.steps);
    }
    raw.wall_seconds = spent_wall();
    raw.cpu_seconds = spent_cpu();
    raw.threads = options.threads;
    return std::move(raw);
  };

  if (resume) {
    const io::Checkpoint& c = resume->checkpoint;
    suspension.restore(c.suspension);
    profiles.restore(c.profile_sums);
    previous = c.previous;
    fluxes = c.fluxes;
    cell_velocities = c.cell_velocities;
    raw = resume->series;
    wall_before = c.wall_seconds;
    cpu_before = c.cpu_seconds;
    log << fmt::format("resuming from the checkpoint at {}\n", where(c.step));
  } else {
    profiles.add(suspension);
    record(0);
    snapshot(0);
    fields(0);
  }
  for (std::int64_t step = first_step + 1; step <= steps; ++step) {
    try {
      suspension.step();
    } catch (const suspension::StepFailure& e) {
      throw RunFailure(fmt::format("{}: {}", where(step), e.what()));
    }
    if (step % profile_every == 0 || step % interval == 0) profiles.add(suspension);
    if (step % interval == 0) record(step);
    if (step % p.snapshot_interval == 0) snapshot(step);
    if (p.field_interval > 0 && step % p.field_interval == 0) fields(step);
    progress.update(step);
    const double reached = static_cast<double>(step) / p.steps_per_strain;
    if (target > 0 && step % interval == 0 && reached >= min_strain) {
      const double error = flux_ratio_relative_error(fluxes, cell_velocities);
      if (error <= target) {
        final_state(step);
        log << fmt::format("stopped at strain {:.4g}: relative error of flux_ratio {:.3g} <= {:.3g}\n",
                           reached, error, target);
        return finished();
      }
    }
    if (checkpoints.stop && *checkpoints.stop) {
      save(step);
      throw Interrupted(fmt::format("checkpoint written at {}", where(step)));
    }
    if (checkpoint_interval > 0 && step % checkpoint_interval == 0 && step < steps) save(step);
  }
  final_state(steps);
  return finished();
}

}  // namespace rbc::run
