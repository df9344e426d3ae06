#include "observe/stream_function.hpp"

#include <stdexcept>

namespace rbc::observe {

std::vector<double> stream_function(const FieldSnapshot& f, double frame_velocity) {
  std::vector<double> psi;
  psi.reserve(static_cast<std::size_t>(f.nx) * static_cast<std::size_t>(f.ny + 1));
  for (int x = 0; x < f.nx; ++x) {
    double integral = 0.0;
    psi.push_back(integral);
    for (int y = 0; y < f.ny; ++y) {
      integral += f.velocity_x[static_cast<std::size_t>(y * f.nx + x)] - frame_velocity;
      psi.push_back(integral);
    }
  }
  return psi;
}

double cells_velocity(const FieldSnapshot& f) {
  double sum = 0, inside = 0;
  for (std::size_t k = 0; k < f.inside.size(); ++k) {
    sum += f.velocity_x[k] * f.inside[k];
    inside += f.inside[k];
  }
  if (!(inside > 0)) throw std::invalid_argument("no lattice node lies inside a cell");
  return sum / inside;
}

}  // namespace rbc::observe
