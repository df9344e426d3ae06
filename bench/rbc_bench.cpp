// rbc-bench: speed of the fluid step (Google Benchmark). Each benchmark reports MLUPS,
// million lattice-node updates per second. Numbers and the roofline: docs/performance.md.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "fluid/fluid.hpp"

namespace {

using rbc::fluid::Collision;

void fluid_step(benchmark::State& state, Collision collision, bool tau_field) {
  rbc::fluid::FluidConfig c;
  c.nx = static_cast<int>(state.range(0));
  c.ny = static_cast<int>(state.range(1));
  c.collision = collision;
  c.tau = 1.0;
  c.force_x = 1e-6;
  omp_set_num_threads(static_cast<int>(state.range(2)));
  rbc::fluid::Fluid fluid(c);
  if (tau_field) fluid.tau();  // allocated: the kernel reads a per-node relaxation time
  for (auto _ : state) {
    fluid.step();
    benchmark::ClobberMemory();
  }
  const double nodes = static_cast<double>(c.nx) * c.ny;
  state.counters["MLUPS"] = benchmark::Counter(nodes * 1e-6 * static_cast<double>(state.iterations()),
                                               benchmark::Counter::kIsRate);
  state.counters["threads"] = static_cast<double>(state.range(2));
}

void sizes(benchmark::internal::Benchmark* b) {
  for (const int threads : {1, 2}) {
    b->Args({240, 60, threads});
    b->Args({900, 200, threads});
  }
  b->ArgNames({"nx", "ny", "threads"})->UseRealTime()->MinTime(0.5);
}

}  // namespace

BENCHMARK_CAPTURE(fluid_step, bgk, Collision::bgk, false)->Apply(sizes);
BENCHMARK_CAPTURE(fluid_step, trt, Collision::trt, false)->Apply(sizes);
BENCHMARK_CAPTURE(fluid_step, bgk_tau_field, Collision::bgk, true)->Apply(sizes);
BENCHMARK_CAPTURE(fluid_step, trt_tau_field, Collision::trt, true)->Apply(sizes);

BENCHMARK_MAIN();
