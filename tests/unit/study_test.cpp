// Study expansion: cartesian sweeps, profile precedence, names derived from parameters.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "study/study.hpp"
#include "temp_files.hpp"

namespace rbc::study {
namespace {

namespace fs = std::filesystem;

using Files = rbc::testing::TempFiles;

TEST(Study, CartesianSweepUnderAProfile) {
  Files f;
  const auto study = f.write("s.toml", R"([study]
name = "fig"
[base.flow]
capillary = 25.0
[base.run]
strain = 999.0
[sweep]
"cells.hematocrit" = [0.1, 0.2]
"adhesion.energy" = [0.0, 36.81, 73.63]
)");
  const auto profile = f.write("p.toml", "[numerics]\nradius_lattice = 5.0\n[run]\nstrain = 2.0\n");
  const Study s = expand(study, profile);
  EXPECT_EQ(s.name, "fig");
  ASSERT_EQ(s.cases.size(), 6u);
  for (const Case& c : s.cases) {
    EXPECT_DOUBLE_EQ(c.scene.run.strain, 2.0);  // the profile overrides the study's base
    EXPECT_DOUBLE_EQ(c.scene.numerics.radius_lattice, 5.0);
    EXPECT_DOUBLE_EQ(c.scene.flow.capillary, 25.0);
  }
  std::set<std::string> names;
  for (const Case& c : s.cases) names.insert(c.name);
  EXPECT_TRUE(names.contains("ca25_lam1_eps0_phi0.2"));
  EXPECT_TRUE(names.contains("ca25_lam1_eps36.81_phi0.1"));
  EXPECT_TRUE(names.contains("ca25_lam1_eps73.63_phi0.2"));
}

// Sweep groups: each [[sweep]] its own product, the union of all (the seed's eps_bar per Ca).
TEST(Study, SweepGroupsGiveTheUnionOfTheirProducts) {
  Files f;
  const auto study = f.write("s.toml", R"([study]
name = "fig"
[[sweep]]
"flow.capillary" = [0.9]
"adhesion.energy" = [0.0, 5.2]
"cells.hematocrit" = [0.1, 0.2]
[[sweep]]
"flow.capillary" = [9.0]
"adhesion.energy" = [0.0, 27.5, 53.0]
"cells.hematocrit" = [0.1]
)");
  const auto profile = f.write("p.toml", "[run]\nstrain = 2.0\n");
  const Study s = expand(study, profile);
  ASSERT_EQ(s.cases.size(), 7u);
  std::set<std::string> names;
  for (const Case& c : s.cases) names.insert(c.name);
  EXPECT_TRUE(names.contains("ca0.9_lam1_eps5.2_phi0.2"));
  EXPECT_TRUE(names.contains("ca9_lam1_eps53_phi0.1"));
  EXPECT_FALSE(names.contains("ca9_lam1_eps5.2_phi0.1"));
}

TEST(Study, PinnedKeysOverrideTheProfile) {
  Files f;
  const auto study = f.write("s.toml", R"([study]
name = "fig"
[base.numerics]
radius_lattice = 3.0
[pinned.numerics]
radius_lattice = 10.0
[sweep]
"cells.count" = [1]
)");
  const auto profile = f.write("p.toml", "[numerics]\nradius_lattice = 5.0\n[run]\nstrain = 2.0\n");
  const Study s = expand(study, profile);
  ASSERT_EQ(s.cases.size(), 1u);
  EXPECT_DOUBLE_EQ(s.cases[0].scene.numerics.radius_lattice, 10.0);
  EXPECT_DOUBLE_EQ(s.cases[0].scene.run.strain, 2.0);
}

TEST(Study, NonDefaultKeysEnterTheName) {
  units::Scene reference;
  units::Scene s;
  s.flow.reynolds = 0.5;
  s.numerics.collision = "bgk";
  EXPECT_EQ(case_name(s, reference), "ca25_lam1_eps0_phi0_reynolds0.5_collisionbgk");
}

TEST(Study, BadStudiesAreRefused) {
  Files f;
  const auto profile = f.write("p.toml", "");
  EXPECT_THROW(expand(f.write("a.toml", "[study]\nname = \"x\"\n[sweep]\n\"flow.capilary\" = [1.0]\n"),
                      profile),
               std::invalid_argument);
  EXPECT_THROW(expand(f.write("b.toml", "[sweep]\n\"flow.capillary\" = [1.0]\n"), profile),
               std::invalid_argument);  // no name
  EXPECT_THROW(expand(f.write("c.toml", "[study]\nname = \"x\"\n[sweep]\n\"flow.capillary\" = []\n"),
                      profile),
               std::invalid_argument);
}

// A figure's study may take (some of) another study's cases: same scenes, same directories.
TEST(Study, CasesOfAnotherStudyAreSelectedByValue) {
  Files f;
  f.write("all.toml", R"([study]
name = "all"
[[sweep]]
"flow.capillary" = [0.9]
"adhesion.energy" = [0.0, 5.2]
"cells.hematocrit" = [0.1, 0.2, 0.4]
[[sweep]]
"flow.capillary" = [9.0]
"adhesion.energy" = [0.0, 27.5]
"cells.hematocrit" = [0.1, 0.4]
)");
  const auto profile = f.write("p.toml", "[run]\nstrain = 2.0\n");
  const auto some = f.write("some.toml", R"([study]
name = "some"
cases_of = "all"
[select]
"cells.hematocrit" = [0.1, 0.4]
"flow.capillary" = [9]
)");
  const Study all = expand((f.dir / "all.toml").string(), profile);
  const Study s = expand(some, profile);
  EXPECT_EQ(s.name, "some");
  ASSERT_EQ(s.cases.size(), 4u);
  for (const Case& c : s.cases) {
    EXPECT_DOUBLE_EQ(c.scene.flow.capillary, 9.0);
    bool in_all = false;
    for (const Case& a : all.cases) in_all = in_all || (a.name == c.name && a.scene_text == c.scene_text);
    EXPECT_TRUE(in_all) << c.name;
  }
  const auto every = f.write("every.toml", "[study]\nname = \"every\"\ncases_of = \"all\"\n");
  EXPECT_EQ(expand(every, profile).cases.size(), all.cases.size());
}

// A study that extends another: that study's cases unchanged (so the same runs), then the new
// points of its own sweep; a point both name is one case.
TEST(Study, ExtendingAStudyAddsItsNewPointsToThatStudysCases) {
  Files f;
  f.write("ladder.toml", R"([study]
name = "ladder"
replicated = true
[base.flow]
reynolds = 1.0
[[sweep]]
"flow.capillary" = [25.0]
"adhesion.energy" = [0.0, 36.81]
"cells.hematocrit" = [0.1, 0.4]
[[sweep]]
"flow.capillary" = [0.9]
"flow.reynolds" = [0.4]
"adhesion.energy" = [220.91]
"cells.hematocrit" = [0.1]
)");
  const auto profile = f.write("p.toml", "[run]\nstrain = 2.0\n[replicas]\nseeds = 2\n");
  const auto longer = f.write("longer.toml", R"([study]
name = "longer"
extends = "ladder"
replicated = true
[base.flow]
reynolds = 1.0
[[sweep]]
"flow.capillary" = [25.0]
"adhesion.energy" = [36.81, 441.82]
"cells.hematocrit" = [0.1, 0.4]
)");
  const Study ladder = expand((f.dir / "ladder.toml").string(), profile);
  const Study s = expand(longer, profile);
  EXPECT_EQ(s.name, "longer");
  ASSERT_EQ(ladder.cases.size(), 10u);  // 5 points x 2 seeds
  ASSERT_EQ(s.cases.size(), ladder.cases.size() + 4);  // 441.82 at two phi, two seeds each
  for (std::size_t i = 0; i < ladder.cases.size(); ++i) {
    EXPECT_EQ(s.cases[i].name, ladder.cases[i].name);
    EXPECT_EQ(s.cases[i].scene_text, ladder.cases[i].scene_text);
  }
  for (std::size_t i = ladder.cases.size(); i < s.cases.size(); ++i) {
    EXPECT_DOUBLE_EQ(s.cases[i].scene.adhesion.energy, 441.82) << s.cases[i].name;
    EXPECT_DOUBLE_EQ(s.cases[i].scene.flow.reynolds, 1.0);
  }
  const auto self = f.write("self.toml", "[study]\nname = \"self\"\nextends = \"self\"\n");
  EXPECT_THROW(expand(self, profile), std::invalid_argument);
  const auto none = f.write("none.toml", "[study]\nname = \"none\"\nextends = \"nowhere\"\n");
  EXPECT_THROW(expand(none, profile), std::invalid_argument);
  const auto both = f.write("both.toml", "[study]\nname = \"both\"\nextends = \"ladder\"\ncases_of = \"ladder\"\n");
  EXPECT_THROW(expand(both, profile), std::invalid_argument);
  const auto chained = f.write("chained.toml", "[study]\nname = \"chained\"\nextends = \"longer\"\n");
  EXPECT_THROW(expand(chained, profile), std::invalid_argument);
}

// Replicas: the profile's seeds per point for a replicated study, each a case (and directory)
// of its own; studies that are not replicated, and cases_of selections that are not, get the
// first seed only.
TEST(Study, ReplicatedStudiesRunEachPointWithThePlacementSeedsOfTheProfile) {
  Files f;
  f.write("fits.toml", R"([study]
name = "fits"
replicated = true
[sweep]
"cells.hematocrit" = [0.1, 0.2]
)");
  f.write("plain.toml", "[study]\nname = \"plain\"\n[sweep]\n\"cells.hematocrit\" = [0.1, 0.2]\n");
  const auto profile = f.write("p.toml", "[run]\nstrain = 2.0\n[replicas]\nseeds = 3\n");
  const Study s = expand((f.dir / "fits.toml").string(), profile);
  ASSERT_EQ(s.cases.size(), 6u);
  std::set<std::string> names;
  for (const Case& c : s.cases) {
    names.insert(c.name);
    EXPECT_EQ(c.scene.cells.seed, 1 + c.replica);
    EXPECT_DOUBLE_EQ(c.scene.run.strain, 2.0);
  }
  EXPECT_EQ(names.size(), 6u);
  EXPECT_TRUE(names.contains("ca25_lam1_eps0_phi0.1"));  // the first seed keeps its name
  EXPECT_TRUE(names.contains("ca25_lam1_eps0_phi0.1_seed2"));
  EXPECT_TRUE(names.contains("ca25_lam1_eps0_phi0.2_seed3"));

  EXPECT_EQ(expand((f.dir / "plain.toml").string(), profile).cases.size(), 2u);
  const auto one = f.write("one.toml", "[study]\nname = \"one\"\ncases_of = \"fits\"\n");
  const Study firsts = expand(one, profile);
  ASSERT_EQ(firsts.cases.size(), 2u);
  for (const Case& c : firsts.cases) EXPECT_EQ(c.scene.cells.seed, 1);
  const auto all = f.write("all.toml", "[study]\nname = \"all\"\ncases_of = \"fits\"\nreplicated = true\n");
  EXPECT_EQ(expand(all, profile).cases.size(), 6u);
  // Without [replicas] one seed.
  EXPECT_EQ(expand((f.dir / "fits.toml").string(), f.write("q.toml", "")).cases.size(), 2u);

  for (const char* bad : {"[replicas]\nseeds = 0\n", "[replicas]\nseeds = 2.5\n",
                          "[replicas]\ncount = 2\n", "replicas = 3\n"})
    EXPECT_THROW(expand((f.dir / "fits.toml").string(), f.write("bad.toml", bad)), std::invalid_argument)
        << bad;
  EXPECT_THROW(expand(f.write("b.toml", "[study]\nname = \"b\"\nreplicated = \"yes\"\n"), profile),
               std::invalid_argument);

  // A study's own seeds: at least that many per point, the profile's where it has more.
  const auto more = f.write("more.toml", "[study]\nname = \"more\"\nreplicated = true\nseeds = 4\n[sweep]\n\"cells.hematocrit\" = [0.1, 0.2]\n");
  const Study four = expand(more, profile);
  EXPECT_EQ(four.cases.size(), 8u);
  EXPECT_EQ(four.replicas.seeds, 4);
  EXPECT_EQ(four.replicas.max_seeds, 4);
  EXPECT_EQ(four.cases.back().scene.cells.seed, 4);
  EXPECT_EQ(expand(more, f.write("five.toml", "[replicas]\nseeds = 5\n")).cases.size(), 10u);
  // A top-up's seeds for one of its points, bounded by the study's seeds where the profile's
  // max_seeds is lower.
  const Study topped = expand(more, profile, {{"ca25_lam1_eps0_phi0.1", 6}});
  EXPECT_EQ(topped.cases.size(), 8u);
  EXPECT_EQ(expand(more, f.write("wide.toml", "[replicas]\nseeds = 2\nmax_seeds = 8\ntarget_error = 0.05\n"),
                   {{"ca25_lam1_eps0_phi0.1", 6}}).cases.size(), 10u);
  EXPECT_THROW(expand(f.write("of.toml", "[study]\nname = \"of\"\ncases_of = \"more\"\nseeds = 4\n"), profile), std::invalid_argument);
  for (const char* bad : {"seeds = 0\nreplicated = true\n", "seeds = 2.5\nreplicated = true\n", "seeds = \"4\"\nreplicated = true\n", "seeds = 4\n"})
    EXPECT_THROW(expand(f.write("bad.toml", std::string("[study]\nname = \"bad\"\n") + bad), profile), std::invalid_argument)
        << bad;
}

TEST(Study, BadSelectionsAreRefused) {
  Files f;
  f.write("all.toml", "[study]\nname = \"all\"\n[sweep]\n\"cells.hematocrit\" = [0.1, 0.2]\n");
  const auto profile = f.write("p.toml", "");
  const auto bad = [&](const std::string& name, const std::string& text) {
    EXPECT_THROW(expand(f.write(name, text), profile), std::invalid_argument) << text;
  };
  bad("a.toml", "[study]\nname = \"a\"\ncases_of = \"none\"\n");  // no such study
  bad("b.toml", "[study]\nname = \"b\"\ncases_of = \"all\"\n[select]\n\"cells.hematocrit\" = [0.3]\n");
  bad("c.toml", "[study]\nname = \"c\"\ncases_of = \"all\"\n[select]\n\"cells.hematokrit\" = [0.1]\n");
  bad("d.toml", "[study]\nname = \"d\"\ncases_of = \"all\"\n[sweep]\n\"cells.hematocrit\" = [0.1]\n");
  bad("e.toml", "[study]\nname = \"e\"\n[select]\n\"cells.hematocrit\" = [0.1]\n");
  bad("f.toml", "[study]\nname = \"f\"\ncases_of = \"b\"\n");  // b has cases_of itself
}

}  // namespace
}  // namespace rbc::study
