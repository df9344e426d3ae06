#include "observe/profile_average.hpp"

#include <stdexcept>

#include "ibm/interior.hpp"
#include "observe/channel_flow.hpp"

namespace rbc::observe {

std::vector<double> concentration_profile(const suspension::Suspension& s) {
  const fluid::Fluid& f = s.fluid();
  const ibm::LatticeShape lattice{f.nx(), f.ny()};
  std::vector<double> profile(static_cast<std::size_t>(f.ny()), 0.0);
  std::vector<std::vector<double>> scratch;
  for (std::size_t c = 0; c < s.cells().count(); ++c)
    ibm::for_each_inside(s.cells().cell(c), lattice, scratch, [&](int, int y) {
      profile[static_cast<std::size_t>(y)] += 1.0 / f.nx();
    });
  return profile;
}

void ProfileAverage::add(const suspension::Suspension& s) {
  const std::vector<double> u = sample_channel_flow(s.fluid()).velocity;
  if (sum_.samples == 0) sum_.velocity.assign(u.size(), 0.0);
  for (std::size_t j = 0; j < u.size(); ++j) sum_.velocity[j] += u[j];
  if (s.cells().count() > 0) {
    const std::vector<double> c = concentration_profile(s);
    if (sum_.samples == 0) sum_.concentration.assign(c.size(), 0.0);
    for (std::size_t j = 0; j < c.size(); ++j) sum_.concentration[j] += c[j];
  }
  ++sum_.samples;
}

Profiles ProfileAverage::take() {
  if (sum_.samples == 0) throw std::logic_error("ProfileAverage::take before any add");
  Profiles mean = std::move(sum_);
  sum_ = {};
  const double n = static_cast<double>(mean.samples);
  for (double& u : mean.velocity) u /= n;
  for (double& c : mean.concentration) c /= n;
  return mean;
}

}  // namespace rbc::observe
