#include "suspension/placement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "ibm/kernel.hpp"
#include "membrane/cell_shape.hpp"

namespace rbc::suspension {
namespace {

using membrane::Vec2;
constexpr double pi = std::numbers::pi;

// Uniform in [0, 1) from the raw 64-bit engine: std:: distributions differ between library
// versions, this does not, so a seed gives the same cells everywhere.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

struct Placer {
  std::vector<Vec2> shape;  // the cell at the origin, long axis along x
  double half_length = 0, half_width = 0;
  double length = 0, width = 0;
  Clearance clearance{};
  std::vector<Vec2> centre;
  std::vector<double> angle;

  std::vector<Vec2> nodes(std::size_t c) const { return nodes_at(centre[c], angle[c]); }
  std::vector<Vec2> nodes_at(Vec2 at, double a) const {
    std::vector<Vec2> r(shape.size());
    const double cs = std::cos(a), sn = std::sin(a);
    for (std::size_t k = 0; k < shape.size(); ++k)
      r[k] = at + Vec2{cs * shape[k].x - sn * shape[k].y, sn * shape[k].x + cs * shape[k].y};
    return r;
  }

  bool off_walls(const std::vector<Vec2>& r) const {
    return std::all_of(r.begin(), r.end(), [&](Vec2 q) {
      return q.y >= clearance.wall && q.y <= width - clearance.wall;
    });
  }

  // Does a cell at (at, a) keep its clearance from every placed cell but `skip`?
  bool fits(Vec2 at, double a, std::size_t skip) const {
    const std::vector<Vec2> r = nodes_at(at, a);
    if (!off_walls(r)) return false;
    const double reach = 2.0 * half_length + clearance.cells;
    for (std::size_t c = 0; c < centre.size(); ++c) {
      if (c == skip) continue;
      Vec2 d = at - centre[c];
      d.x -= length * std::round(d.x / length);
      if (d.x * d.x + d.y * d.y >= reach * reach) continue;
      const std::vector<Vec2> q = nodes(c);
      for (const Vec2& u : r)
        for (const Vec2& v : q) {
          Vec2 e = u - v;
          e.x -= length * std::round(e.x / length);
          if (e.x * e.x + e.y * e.y < clearance.cells * clearance.cells) return false;
        }
    }
    return true;
  }
};

bool random_sequential(Placer& pl, std::size_t n, std::mt19937_64& rng) {
  constexpr int tries = 2000;
  for (std::size_t c = 0; c < n; ++c) {
    bool placed = false;
    for (int t = 0; t < tries && !placed; ++t) {
      const Vec2 at{uniform(rng) * pl.length, uniform(rng) * pl.width};
      const double a = pi * uniform(rng);
      if (pl.fits(at, a, pl.centre.size())) {
        pl.centre.push_back(at);
        pl.angle.push_back(a);
        placed = true;
      }
    }
    if (!placed) return false;
  }
  return true;
}

// Sites of the hexagonal packing of ellipses inflated by half the clearance (an affine image
// of the hexagonal disk packing: rows sqrt(3) b' apart, sites 2 a' apart along a row, every
// other row shifted by a'), fitted to the periodic length and the walls.
std::vector<Vec2> packing_sites(const Placer& pl) {
  // Inflated by half the clearance. (The ellipse with semi-axes a + g/2, b + g/2 lies slightly
  // inside the curve parallel to the cell at distance g/2, so the sites are checked node by
  // node afterwards.)
  const double a = pl.half_length + 0.5 * pl.clearance.cells;
  const double b = pl.half_width + 0.5 * pl.clearance.cells;
  const auto per_row = static_cast<int>(std::floor(pl.length / (2.0 * a)));
  const double lo = pl.clearance.wall + pl.half_width, hi = pl.width - lo;
  std::vector<Vec2> sites;
  if (per_row < 1 || hi < lo) return sites;
  const auto rows = static_cast<int>(std::floor((hi - lo) / (std::sqrt(3.0) * b))) + 1;
  const double pitch = pl.length / per_row;
  const double row_gap = rows > 1 ? (hi - lo) / (rows - 1) : 0.0;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < per_row; ++i)
      sites.push_back({pitch * (i + 0.5 * (j % 2) + 0.25), rows > 1 ? lo + j * row_gap : 0.5 * pl.width});
  return sites;
}

}  // namespace

Clearance placement_clearance(const units::Scene& scene, const units::LatticeParameters& p) {
  // 0.9 sigma between membranes: the contact core (range sigma) starts at 14 % of the wall
  // repulsion's strength and dies out as the cells part; a full sigma would make the seed's
  // densest phi = 0.5 unreachable at W/R0 = 7.5 (35 of the 36 cells fit).
  return {0.9 * p.sigma, ibm::support(ibm::parse_kernel(scene.numerics.kernel))};
}

std::vector<membrane::Vec2> initial_cells(const units::Scene& scene,
                                          const units::LatticeParameters& p) {
  if (p.cells == 0) return {};
  const auto n = static_cast<std::size_t>(p.cells);
  Placer pl;
  pl.shape = membrane::reduced_area_cell(scene.cells.reduced_area, p.radius, p.nodes_per_cell,
                                         {0.0, 0.0}, 0.0);
  for (const Vec2& r : pl.shape) {
    pl.half_length = std::max(pl.half_length, std::abs(r.x));
    pl.half_width = std::max(pl.half_width, std::abs(r.y));
  }
  pl.length = p.nx;
  pl.width = p.ny;
  pl.clearance = placement_clearance(scene, p);

  if (n == 1) {
    pl.centre = {{0.5 * p.nx, 0.5 * p.ny}};
    pl.angle = {0.0};
    if (!pl.off_walls(pl.nodes(0)))
      throw std::invalid_argument("the channel is too narrow for one cell with its wall clearance");
  } else {
    std::mt19937_64 rng(static_cast<std::uint64_t>(scene.cells.seed));
    if (!random_sequential(pl, n, rng)) {
      pl.centre.clear();
      pl.angle.clear();
      std::vector<Vec2> sites = packing_sites(pl);
      if (sites.size() < n)
        throw std::invalid_argument(fmt::format(
            "hematocrit {:.3g} needs {} cells, but at most {} fit in {} x {} with {:.3g} between "
            "membranes and {:.3g} from the walls (lower cells.hematocrit or widen the channel)",
            p.hematocrit, n, sites.size(), p.nx, p.ny, pl.clearance.cells, pl.clearance.wall));
      for (std::size_t k = sites.size() - 1; k > 0; --k)  // Fisher-Yates with our uniform()
        std::swap(sites[k], sites[static_cast<std::size_t>(uniform(rng) * static_cast<double>(k + 1))]);
      pl.centre.assign(sites.begin(), sites.begin() + static_cast<std::ptrdiff_t>(n));
      pl.angle.assign(n, 0.0);
      for (std::size_t c = 0; c < n; ++c)  // the packing of ellipses is exact, the polygon's
        if (!pl.fits(pl.centre[c], 0.0, c))  // clearance is checked node by node
          throw std::invalid_argument(fmt::format(
              "hematocrit {:.3g} ({} cells) cannot be placed with the clearances ({:.3g} between "
              "membranes, {:.3g} from the walls)", p.hematocrit, n, pl.clearance.cells,
              pl.clearance.wall));
      constexpr int sweeps = 200;
      for (int sweep = 0; sweep < sweeps; ++sweep)
        for (std::size_t c = 0; c < n; ++c) {
          const Vec2 at = pl.centre[c] + Vec2{uniform(rng) - 0.5, uniform(rng) - 0.5};
          const double a = pl.angle[c] + 0.1 * (uniform(rng) - 0.5);
          if (pl.fits(at, a, c)) {
            pl.centre[c] = at;
            pl.angle[c] = a;
          }
        }
    }
  }
  std::vector<membrane::Vec2> nodes;
  nodes.reserve(n * pl.shape.size());
  for (std::size_t c = 0; c < n; ++c) {
    const std::vector<Vec2> r = pl.nodes(c);
    nodes.insert(nodes.end(), r.begin(), r.end());
  }
  return nodes;
}

}  // namespace rbc::suspension
