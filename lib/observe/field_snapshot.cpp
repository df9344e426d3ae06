#include "observe/field_snapshot.hpp"

#include "ibm/interior.hpp"

namespace rbc::observe {

FieldSnapshot field_snapshot(const suspension::Suspension& s) {
  const fluid::Fluid& f = s.fluid();
  FieldSnapshot out{f.nx(), f.ny(), {}, {}, {}, {}};
  const auto n = static_cast<std::size_t>(f.nx()) * static_cast<std::size_t>(f.ny());
  const auto at = [nx = f.nx()](int x, int y) { return static_cast<std::size_t>(y * nx + x); };
  out.velocity_x.resize(n);
  out.velocity_y.resize(n);
  out.density.resize(n);
  out.inside.assign(n, 0.0);
  for (int y = 0; y < f.ny(); ++y)
    for (int x = 0; x < f.nx(); ++x) {
      const fluid::Moments m = f.moments(x, y);
      const std::size_t k = at(x, y);
      out.velocity_x[k] = m.ux;
      out.velocity_y[k] = m.uy;
      out.density[k] = m.rho;
    }
  const ibm::LatticeShape lattice{f.nx(), f.ny()};
  std::vector<std::vector<double>> scratch;
  for (std::size_t c = 0; c < s.cells().count(); ++c)
    ibm::for_each_inside(s.cells().cell(c), lattice, scratch, [&](int x, int y) {
      out.inside[at(x, y)] = 1.0;
    });
  return out;
}

}  // namespace rbc::observe
