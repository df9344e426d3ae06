#include "fluid/poiseuille.hpp"

#include <stdexcept>

#include "lattice/d2q9.hpp"

namespace rbc::fluid {

double poiseuille(double g, double eta, double width, double y) {
  return g * y * (width - y) / (2.0 * eta);
}

double magic_parameter(double tau, Collision collision) {
  return collision == Collision::trt ? trt_magic : (tau - 0.5) * (tau - 0.5);
}

double lattice_poiseuille_slip(double g, double tau, Collision collision) {
  return g * (16.0 * magic_parameter(tau, collision) - 3.0) / (24.0 * d2q9::viscosity(tau));
}

double lattice_poiseuille_mean(double g, double tau, Collision collision, int ny) {
  const double nu = d2q9::viscosity(tau);
  double sum = 0.0;
  for (int j = 0; j < ny; ++j) sum += poiseuille(g, nu, ny, j + 0.5);
  return sum / ny + lattice_poiseuille_slip(g, tau, collision);
}

double layered_poiseuille(double g, double width, const std::vector<Layer>& layers, double y) {
  // integral of g (W/2 - s) / eta over [a, b]
  const auto rise = [&](double a, double b, double eta) {
    return g * (0.5 * width * (b - a) - 0.5 * (b * b - a * a)) / eta;
  };
  double u = 0.0;
  double covered = 0.0;
  for (const Layer& l : layers) {
    if (l.from != covered || !(l.to > l.from) || !(l.eta > 0.0))
      throw std::invalid_argument("layers must tile [0, W] in order with positive viscosity");
    if (y <= l.to) return u + rise(l.from, y, l.eta);
    u += rise(l.from, l.to, l.eta);
    covered = l.to;
  }
  throw std::invalid_argument("y lies beyond the last layer");
}

}  // namespace rbc::fluid
