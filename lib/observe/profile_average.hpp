#pragma once
// Time averages of the profiles across the channel between two outputs: the x-averaged fluid
// velocity u_x(y) and the fraction of each lattice row inside cells, accumulated at every call
// of add() (rbc-simulate: ten times per output interval) and handed out, reset, by take().
// An instantaneous profile at the output step alone would alias the cells' passage.
#include <cstddef>
#include <vector>

#include "suspension/suspension.hpp"

namespace rbc::observe {

struct Profiles {
  std::vector<double> velocity;       ///< u_x(y), one value per row
  std::vector<double> concentration;  ///< fraction of row y inside cells (empty without cells)
  std::size_t samples = 0;            ///< instants averaged
};

class ProfileAverage {
 public:
  void add(const suspension::Suspension& s);
  /// The means since the last take (throws std::logic_error if nothing was added).
  Profiles take();
  /// The sums since the last take, and a restart from them (checkpoints).
  const Profiles& sums() const { return sum_; }
  void restore(Profiles sums) { sum_ = std::move(sums); }

 private:
  Profiles sum_;
};

/// The fraction of each lattice row inside cells, now.
std::vector<double> concentration_profile(const suspension::Suspension& s);

}  // namespace rbc::observe
