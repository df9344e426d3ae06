// What a study makes (study/products.hpp): each placeholder becomes the Make text that names its
// files, as recipe and as prerequisite; malformed declarations are refused with a reason.
#include <gtest/gtest.h>

#include <filesystem>

#include "study/products.hpp"
#include "temp_files.hpp"

namespace rbc::study {
namespace {

using Files = rbc::testing::TempFiles;

std::string rules_of(const std::string& products) {
  Files f;
  f.write("other.toml", "[study]\nname = \"other\"\n");  // a study the products may name
  return product_rules("s", read_products(f.write("s.toml", "[study]\nname = \"s\"\n" + products)));
}

TEST(Products, AStudyWithoutProductsMakesItsRunsAverages) {
  EXPECT_EQ(rules_of(""), "s_PRODUCTS := $(addsuffix /avg.json,$(s_CASES))\nstudy-s: $(s_PRODUCTS)\n");
}

TEST(Products, PlaceholdersNameTheirFilesInTheRecipeAndAsPrerequisites) {
  const std::string r = rules_of(R"([[product]]
output = "t.md"
command = "rbc-fit tradeoff {averages} {averages:other} -o {fits}/t.json --table {output}"
[[product]]
output = "t.pdf"
needs = ["t.md"]
reads = ["figures/shared.gp"]
command = "rbc-plot t {fit:hematocrit} {fit:other:adhesion} {extracts} {fields:other} --script {file:figures/t.gp} --profile {profile} --accuracy {profile_file} -o {output}"
)");
  EXPECT_NE(r.find("s_PRODUCTS := $(FIG_DIR)/t.md $(FIG_DIR)/t.pdf\nstudy-s: $(s_PRODUCTS)\n"), std::string::npos) << r;
  EXPECT_NE(r.find("$(FIG_DIR)/t.md: $$(call case_files,avg.json,s) $$(call case_files,avg.json,other) $(BIN)/rbc-fit "
                   "$$(RUNS)/other.cases $$(RUNS)/s.cases | build\n"),
            std::string::npos) << r;
  EXPECT_NE(r.find("\t$(Q)$(BIN)/rbc-fit tradeoff $(call case_files,avg.json,s) $(call case_files,avg.json,other) "
                   "-o $(FITS_DIR)/t.json --table $@ --overwrite\n"),
            std::string::npos) << r;
  EXPECT_NE(r.find("$(FIG_DIR)/t.pdf: $$(FITS_DIR)/s-hematocrit.json $$(FITS_DIR)/other-adhesion.json "
                   "$$(call case_files,extract.h5,s) $$(call case_files,field.h5,other) figures/t.gp $$(PROFILE_FILE) $(BIN)/rbc-plot "
                   "$$(RUNS)/other.cases $$(RUNS)/s.cases $(FIG_DIR)/t.md figures/shared.gp | build\n"),
            std::string::npos) << r;
  EXPECT_NE(r.find("--script figures/t.gp --profile $(PROFILE) --accuracy $(PROFILE_FILE) -o $@ --overwrite"), std::string::npos) << r;
  // Each study read: its case list (make/runs.mk), which a case added or dropped changes.
  // The studies its products read: its own (averages, extracts, a fit) and the ones named.
  EXPECT_NE(r.find("s_READS := other s\n"), std::string::npos) << r;
}

TEST(Products, FinishedAndFailedRunsAreReadApart) {
  const std::string r = rules_of("[[product]]\noutput = \"c.md\"\ncommand = \"rbc-fit profile-choice {finished} {failed} -o {output}\"\n");
  EXPECT_NE(r.find("$(FIG_DIR)/c.md: $$(call finished_runs,s) $(BIN)/rbc-fit $$(RUNS)/s.cases | build"), std::string::npos) << r;
  EXPECT_NE(r.find("$(call finished_runs,s) $(if $(call failed_runs,s),--failed $(call failed_runs,s)) -o $@"), std::string::npos) << r;
}

// The runs still to come (make verdicts) go into the recipe alone: a scene is no run's product.
TEST(Products, RunsStillToComeAreNamedInTheRecipeNotAsPrerequisites) {
  const std::string r = rules_of("[[product]]\noutput = \"v.md\"\ncommand = \"rbc-validate --dense-runs {averages:other} {pending:other} --flux-runs {averages} {pending} -o {output}\"\n");
  EXPECT_NE(r.find("$(FIG_DIR)/v.md: $$(call case_files,avg.json,other) $$(call case_files,avg.json,s) $(BIN)/rbc-validate "
                   "$$(RUNS)/other.cases $$(RUNS)/s.cases | build\n"),
            std::string::npos) << r;
  EXPECT_NE(r.find("--dense-runs $(call case_files,avg.json,other) $(call pending_scenes,other) --flux-runs $(call case_files,avg.json,s) $(call pending_scenes,s) -o $@"),
            std::string::npos) << r;
}

TEST(Products, AJsonProductGoesToTheFits) {
  EXPECT_EQ(product_path("x.json"), "$(FITS_DIR)/x.json");
  EXPECT_EQ(product_path("x.pdf"), "$(FIG_DIR)/x.pdf");
}

TEST(Products, MalformedDeclarationsAreRefusedWithTheirReason) {
  const std::pair<const char*, const char*> bad[] = {
      {"[[product]]\noutput = \"a.md\"\n", "needs output and command"},
      {"[[product]]\noutput = \"a.md\"\ncommand = \"rm -rf {output}\"\n", "must start with rbc-fit"},
      {"[[product]]\noutput = \"a.md\"\ncommand = \"rbc-fit x {average} -o {output}\"\n", "unknown placeholder {average}"},
      {"[[product]]\noutput = \"a.md\"\ncommand = \"rbc-fit x {fit:tradeoff} -o {output}\"\n", "a study's fits are"},
      {"[[product]]\noutput = \"a.md\"\ncommand = \"rbc-fit x {averages -o {output}\"\n", "unknown placeholder"},
      {"[[product]]\noutput = \"a.md\"\ncommand = \"rbc-fit x averages} -o\"\n", "unmatched }"},
      {"[[product]]\noutput = \"d/a.md\"\ncommand = \"rbc-fit x -o {output}\"\n", "without a folder"},
      {"[[product]]\noutput = \"a.md\"\ncommand = \"rbc-fit x -o {output}\"\ncolour = 1\n", "unknown key colour"},
      {"[[product]]\noutput = \"a.md\"\ncommand = \"rbc-fit x -o {output}\"\nneeds = [\"b.md\"]\n", "needs b.md"},
      {"[[product]]\noutput = \"a.md\"\ncommand = \"rbc-fit x -o {output}\"\n[[product]]\noutput = \"a.md\"\ncommand = \"rbc-fit y -o {output}\"\n",
       "a second product a.md"},
      {"[product]\noutput = \"a.md\"\n", "[[product]] entries"},
      {"[[product]]\noutput = \"a.md\"\ncommand = \"rbc-fit x {averages:nosuch} -o {output}\"\n", "reads study nosuch"},
      {"[[product]]\noutput = \"a.md\"\ncommand = \"rbc-fit x {pending:nosuch} -o {output}\"\n", "reads study nosuch"},
      {"[[product]]\noutput = \"a.md\"\ncommand = \"rbc-fit x {fit:nosuch:hematocrit} -o {output}\"\n", "reads study nosuch"},
  };
  for (const auto& [text, why] : bad) {
    try {
      rules_of(text);
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  }
}

// Every shipped study's products read, and every figure (a study's NAME.pdf) carries the caption
// the report shows.
TEST(Products, EveryShippedFigureDeclaresItsCaption) {
  int figures = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(RBC_SOURCE_DIR) / "study")) {
    if (e.path().extension() != ".toml") continue;
    const std::string name = e.path().stem().string();
    std::vector<Product> products;
    ASSERT_NO_THROW(products = read_products(e.path().string())) << name;
    ASSERT_NO_THROW(product_rules(name, products)) << name;
    for (const Product& p : products)
      if (p.output == name + ".pdf") {
        ++figures;
        EXPECT_FALSE(p.caption.empty()) << name;
        EXPECT_EQ(product_caption(e.path().string(), p.output), p.caption);
      }
  }
  EXPECT_EQ(figures, 19);  // the seed's 15, two validation figures, tradeoff, adhesion-range
}

}  // namespace
}  // namespace rbc::study
