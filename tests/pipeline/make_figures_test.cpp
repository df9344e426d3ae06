// The deliverable end to end: `make validate PROFILE=smoke` (every figure, the fits, the claims
// table and the report) into a temporary WORK directory, as a user would run it, then every
// figure rbc-plot knows must be there as PDF and PNG — so the Makefile's figure list and the
// figure registry cannot drift apart — with the ten claims and the report. A second `make`
// must find nothing to redo.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "plot/figure.hpp"

namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(MakeFigures, TheSmokeProfileMakesEveryFigureAndTheClaimsTable) {
  const fs::path work = fs::temp_directory_path() / "rbc_make_figures_smoke";
  fs::remove_all(work);
  fs::create_directories(work);
  // A clean make (not a sub-make of `make test`: its jobserver is not ours).
  const std::string make = "env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL make -C '" RBC_SOURCE_DIR "' --no-print-directory PROFILE=smoke JOBS=2 SKIP_BUILD=1 WORK='" +
                           work.string() + "' BUILD='" RBC_BUILD_DIR "' ";
  ASSERT_EQ(std::system((make + "validate > '" + (work / "make.log").string() + "' 2>&1").c_str()), 0)
      << read(work / "make.log");
  for (const std::string& name : rbc::plot::figure_names())
    for (const char* ext : {".pdf", ".png"}) {
      const fs::path f = work / "figures" / (name + ext);
      EXPECT_TRUE(fs::exists(f) && fs::file_size(f) > 1000) << f;
    }
  const std::string claims = read(work / "figures" / "validation.md");
  for (int claim = 1; claim <= 10; ++claim)
    EXPECT_NE(claims.find("| " + std::to_string(claim) + " |"), std::string::npos) << "claim " << claim;
  const std::string html = read(work / "figures" / "index.html");
  EXPECT_NE(html.find("Cost of profile smoke"), std::string::npos);
  EXPECT_NE(html.find("Table 1"), std::string::npos);
  // Nothing is stale now: make has no simulation, fit or plot left to run.
  ASSERT_EQ(std::system((make + "validate --question > /dev/null 2>&1").c_str()), 0)
      << "a second make validate would redo work";
  fs::remove_all(work);
}

}  // namespace
