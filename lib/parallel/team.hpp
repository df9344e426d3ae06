#pragma once
// Running a block on every thread of an OpenMP team, or directly on this thread when the team
// would have only one.
//
// Why not always `#pragma omp parallel`: libgomp ends every barrier (the explicit ones, those
// implied by `omp for` and `omp single`, and the one closing the region) with a futex wake-up
// system call even in a team of one thread, and `if (false)` still makes such a team. Called
// outside any parallel region, the same orphaned constructs find no team and cost nothing
// (omp_get_thread_num() is 0, omp_get_num_threads() 1, barriers return at once). On a VM,
// where a system call is dear, that matters to a coupled step with six or more barriers
// (docs/performance.md, "What makes it fast").
#include <omp.h>

namespace rbc::parallel {

/// body() on every thread of a team of omp_get_max_threads(); with one, a plain call.
template <class Body>
void on_each_thread(Body&& body) {
  if (omp_get_max_threads() == 1) {
    body();
    return;
  }
#pragma omp parallel
  body();
}

/// As on_each_thread for a body returning bool: whether it returned true on any thread.
template <class Body>
bool on_each_thread_any(Body&& body) {
  if (omp_get_max_threads() == 1) return body();
  bool any = false;
#pragma omp parallel reduction(|| : any)
  any = body();
  return any;
}

}  // namespace rbc::parallel
