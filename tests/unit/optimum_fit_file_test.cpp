// Fit files of the optima as types (results/optimum_fit_file.hpp): a fit reads back group for
// group in the layout the figures and the claims read; another schema version, another kind
// than asked for, or a group lacking a key is refused in one line naming the file.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include "average_fixture.hpp"
#include "fit/optima.hpp"
#include "results/optimum_fit_file.hpp"
#include "temp_files.hpp"

namespace rbc::results {
namespace {

using nlohmann::json;

OptimumFit hematocrit_fit() {
  std::vector<Average> runs;
  for (const double eps : {0.0, 36.81})
    for (const double phi : {0.1, 0.2, 0.3, 0.4, 0.46})
      for (const long seed : {1, 2})
        runs.push_back(testing::average({{"case", {{"adhesion_energy", eps}, {"seed", seed}}},
                                         {"hematocrit", phi},
                                         {"flux_ratio", {{"mean", phi * (0.8 - 1.2 * phi) + 0.001 * static_cast<double>(seed)}, {"stderr", 0.001}}}}));
  return fit::optimal_hematocrit(runs);
}

TEST(OptimumFitFile, AFitReadsBackGroupForGroup) {
  const OptimumFit fit = hematocrit_fit();
  ASSERT_EQ(fit.groups.size(), 2u);
  const json j = to_json(fit);
  EXPECT_EQ(j["schema"], fit_schema);
  EXPECT_EQ(j["fit"], "optimal_hematocrit");
  EXPECT_FALSE(j["groups"][0]["case"].contains("seed"));
  EXPECT_TRUE(j["groups"][0]["data"][0].contains("phi"));
  EXPECT_EQ(j["groups"][0]["data"][0]["seeds"], json({1, 2}));
  EXPECT_TRUE(j["groups"][0]["phi_star"].is_object());
  EXPECT_TRUE(j["groups"][0]["phi_data_star"].is_object());  // where the data peak, beside the fit's vertex
  EXPECT_TRUE(j["groups"][0]["flux_ratio_data_extreme"].is_object());
  // Degrees of freedom: a point of two seeds has one; the optimum its fit's effective count.
  EXPECT_EQ(j["groups"][0]["data"][0]["dof"], 1.0);
  EXPECT_TRUE(j["groups"][0]["phi_star_dof"].is_number()) << j["groups"][0];
  const OptimumFit back = optimum_fit_from_json(j, "test");
  EXPECT_EQ(to_json(back), j);
  EXPECT_DOUBLE_EQ(back.groups[1].key.case_.adhesion_energy, 36.81);
  EXPECT_DOUBLE_EQ(back.groups[0].star->mean, fit.groups[0].star->mean);
  EXPECT_DOUBLE_EQ(back.groups[0].data_star->mean, fit.groups[0].data_star->mean);
  // The eps_bar fits span adhesion_energy and reynolds: their keys leave them out.
  const OptimumFit adhesion = fit::optimal_adhesion(back);
  const json a = to_json(adhesion);
  ASSERT_EQ(a["groups"].size(), 1u);
  EXPECT_FALSE(a["groups"][0]["case"].contains("adhesion_energy"));
  EXPECT_EQ(a["groups"][0]["data"][0]["adhesion_energy"], 36.81);
  EXPECT_EQ(to_json(optimum_fit_from_json(a, "adhesion")), a);
  EXPECT_FALSE(parameter(adhesion.groups[0].key, "adhesion_energy").has_value());
  EXPECT_EQ(parameter(adhesion.groups[0].key, "capillary"), 25.0);
}

TEST(OptimumFitFile, AnotherVersionKindOrLayoutIsRefusedInOneLine) {
  testing::TempFiles files;
  json j = to_json(hematocrit_fit());
  const std::string good = files.write("h.json", j.dump());
  EXPECT_NO_THROW(read_optimum_fit(good, OptimumKind::optimal_hematocrit));
  const auto refusal = [&](const json& doc, OptimumKind kind) {
    try {
      read_optimum_fit(files.write("x.json", doc.dump()), kind);
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(refusal(j, OptimumKind::minimal_viscosity).find("not an rbc-fit output of kind minimal_viscosity"), std::string::npos);
  json other = j;
  other["schema"] = fit_schema + 1;
  EXPECT_NE(refusal(other, OptimumKind::optimal_hematocrit).find(fmt::format("fit file of schema version {}", fit_schema + 1)),
            std::string::npos);
  json broken = j;
  broken["groups"][1]["case"].erase("kernel");
  EXPECT_NE(refusal(broken, OptimumKind::optimal_hematocrit).find("lacks \"groups.1.case.kernel\""), std::string::npos);
  json unversioned = j;
  unversioned.erase("schema");  // written before the key: version 1's layout, without the dof
  EXPECT_NE(refusal(unversioned, OptimumKind::optimal_hematocrit).find(fmt::format("schema version 1, this build reads version {}", fit_schema)),
            std::string::npos);
}

}  // namespace
}  // namespace rbc::results
