#include "fluid/health.hpp"

#include <fmt/format.h>

#include <cmath>

namespace rbc::fluid {

std::optional<std::string> find_bad_population(const Fluid& fluid) {
  const Populations& f = fluid.populations();
  for (int y = 0; y < fluid.ny(); ++y)
    for (int x = 0; x < fluid.nx(); ++x)
      for (std::size_t i = 0; i < d2q9::Q; ++i) {
        const double v = f.at(i, x, y);
        if (std::isnan(v) || std::isinf(v))
          return fmt::format("non-finite population f_{} = {} at node ({}, {}): the scheme went "
                             "unstable (too large a force or velocity for this resolution)",
                             i, v, x, y);
        if (v < 0)
          return fmt::format("negative population f_{} = {:.3g} at node ({}, {}): the flow is "
                             "too fast or too sheared for the lattice (lower flow.reynolds)",
                             i, v, x, y);
      }
  return std::nullopt;
}

}  // namespace rbc::fluid
