// Population storage: what is stored is f_i - w_i (fluid/populations.hpp), so a population
// keeps the digits of its deviation from rest even in the single-precision build (RBC_FLOAT):
// storing f_i itself in float would lose them to w_i (error ~ w_i 6e-8, here ~1e-8).
#include <gtest/gtest.h>

#include <cmath>

#include "fluid/populations.hpp"

namespace rbc::fluid {
namespace {

#ifdef RBC_FLOAT_POPULATIONS
static_assert(sizeof(Stored) == sizeof(float), "RBC_FLOAT stores populations in float");
#endif

TEST(Populations, StoreDeviationsFromRestSoFloatKeepsTheirDigits) {
  Populations p(4, 3);
  for (std::size_t i = 0; i < d2q9::Q; ++i) EXPECT_EQ(p.at(i, 1, 1), d2q9::w[i]);  // starts at rest
  // Deviations of 1e-4 ... 1e-3 come back to the storage type's relative precision (float:
  // 6e-8 of the deviation, ~1e-11 here; f_i itself in float would err by ~w_i 6e-8 >= 1.6e-9).
  const double relative = sizeof(Stored) == sizeof(float) ? 6e-8 : 2e-16;
  for (std::size_t i = 0; i < d2q9::Q; ++i) {
    const double f = d2q9::w[i] + 1.234567e-4 * static_cast<double>(i + 1);
    p.set(i, 2, 1, f);
    EXPECT_NEAR(p.at(i, 2, 1) - d2q9::w[i], f - d2q9::w[i], relative * (f - d2q9::w[i])) << i;
    EXPECT_EQ(static_cast<double>(p.deviation(i, 2, 1)), static_cast<double>(static_cast<Stored>(f - d2q9::w[i])));
  }
  // Streaming reads the upstream node.
  EXPECT_EQ(p.pulled(1, 3, 1), p.at(1, 2, 1));
}

}  // namespace
}  // namespace rbc::fluid
