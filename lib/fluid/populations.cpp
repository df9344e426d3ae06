#include "fluid/populations.hpp"

#include <stdexcept>

namespace rbc::fluid {
namespace {
int checked_extent(int n) {
  if (n < 1) throw std::invalid_argument("lattice must have at least one node each way");
  return n;
}
}  // namespace

Populations::Populations(int nx, int ny)
    : nx_(checked_extent(nx)), ny_(checked_extent(ny)), stride_(nx_ + 2),
      size_(static_cast<std::size_t>(nx + 2) * static_cast<std::size_t>(ny + 2)),
      values_(d2q9::Q * size_, Stored{0}) {}

}  // namespace rbc::fluid
