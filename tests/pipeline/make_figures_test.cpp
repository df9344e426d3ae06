// The deliverable end to end: `make validate PROFILE=smoke` (every figure, the fits, the claims
// table and the report) into a temporary WORK directory, as a user would run it, then every
// figure rbc-plot knows must be there as PDF and PNG — so the Makefile's figure list and the
// figure registry cannot drift apart — with the ten claims and the report. A second `make`
// must find nothing to redo. Before that, a first `make` is interrupted as Ctrl-C would (SIGINT
// to its process group) once some runs are done: the rerun must keep those and resume the
// interrupted ones from their checkpoints. The smoke profile runs two placement seeds per point
// of the replicated studies, and the fits must pool them. Then `make study-adhesion-range`, which
// makes the one figure beyond the seed's.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <initializer_list>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "plot/figure.hpp"

namespace {

namespace fs = std::filesystem;
using rbc::pipeline::wait_exit;
using rbc::pipeline::wait_until;

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Every finished run (raw.h5) under `runs` with its modification time.
std::map<fs::path, fs::file_time_type> finished_runs(const fs::path& runs) {
  std::map<fs::path, fs::file_time_type> out;
  if (fs::exists(runs))
    for (const auto& e : fs::recursive_directory_iterator(runs))
      if (e.path().filename() == "raw.h5") out[e.path()] = e.last_write_time();
  return out;
}

bool any_checkpoint(const fs::path& runs) {
  for (const auto& e : fs::recursive_directory_iterator(runs))
    if (e.path().extension() == ".checkpoint") return true;
  return false;
}

/// An empty WORK directory of this name under the temporary directory.
fs::path fresh_work(const std::string& name) {
  const fs::path work = fs::temp_directory_path() / name;
  fs::remove_all(work);
  fs::create_directories(work);
  return work;
}

/// `make` at the smoke profile into `work`, followed by its goals. A clean make (not a sub-make
/// of `make test`: its jobserver is not ours).
std::string smoke_make(const fs::path& work) {
  // (timeout: no make here runs without a deadline)
  return "env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL timeout --foreground 1500 make -C '" RBC_SOURCE_DIR "' --no-print-directory PROFILE=smoke JOBS=2 SKIP_BUILD=1 WORK='" +
         work.string() + "' BUILD='" RBC_BUILD_DIR "' ";
}

/// What `make -n GOAL` would do in `work`: the simulations it would run, the rbc-validate lines,
/// and how many avg.json follow the last `runs_flag` (the runs the claims are judged on).
struct Plan {
  std::vector<std::string> simulations, validations;
  std::size_t judged_runs = 0;
  std::string log;
};

Plan dry_run(const fs::path& work, const std::string& goal, const std::string& runs_flag) {
  Plan plan;
  EXPECT_EQ(std::system((smoke_make(work) + "-n " + goal + " > '" + (work / "plan.log").string() + "' 2>&1").c_str()), 0)
      << read(work / "plan.log");
  plan.log = read(work / "plan.log");
  std::istringstream lines(plan.log);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("bin/rbc-simulate ") != std::string::npos) plan.simulations.push_back(line);
    if (line.find("bin/rbc-validate ") != std::string::npos) plan.validations.push_back(line);
  }
  // The recipe's continuation lines are printed as written, so the runs follow the flag, not
  // necessarily on the rbc-validate line itself.
  if (const std::size_t from = plan.log.rfind(runs_flag); from != std::string::npos)
    for (std::size_t at = plan.log.find("/avg.json", from); at != std::string::npos; at = plan.log.find("/avg.json", at + 1))
      ++plan.judged_runs;
  return plan;
}

std::size_t count_with(const std::vector<std::string>& lines, std::initializer_list<const char*> parts) {
  return static_cast<std::size_t>(std::count_if(lines.begin(), lines.end(), [&](const std::string& line) {
    return std::all_of(parts.begin(), parts.end(), [&](const char* part) { return line.find(part) != std::string::npos; });
  }));
}

// A study judged on its own runs: one rbc-validate, checking only `claims`, reading each of
// the study's runs.
void expect_judged_alone(const Plan& plan, const std::string& claims, std::size_t runs) {
  ASSERT_EQ(plan.validations.size(), 1u);
  EXPECT_NE(plan.validations[0].find("--claims " + claims + " "), std::string::npos) << plan.validations[0];
  EXPECT_EQ(plan.judged_runs, runs);
}

TEST(MakeFigures, TheSmokeProfileMakesEveryFigureAndTheClaimsTable) {
  const fs::path work = fresh_work("rbc_make_figures_smoke");
  const std::string make = smoke_make(work);
  // Interrupted once a few runs are done.
  const pid_t pid = fork();
  if (pid == 0) {
    setsid();  // its own process group, as a shell job
    const std::string command = make + "validate > '" + (work / "interrupted.log").string() + "' 2>&1";
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  const fs::path runs = work / "runs" / "smoke";
  ASSERT_TRUE(wait_until([&] { return finished_runs(runs).size() >= 4; }, pid, 600))
      << "four runs not finished within 600 s, or make ended first: " << read(work / "interrupted.log");
  kill(-pid, SIGINT);
  ASSERT_TRUE(wait_exit(pid, 300, true)) << "make still running 300 s after SIGINT: killed";
  const auto before = finished_runs(runs);
  const bool checkpointed = any_checkpoint(runs);
  RecordProperty("interrupted_run_checkpointed", checkpointed ? "yes" : "no");
  ASSERT_EQ(std::system((make + "validate > '" + (work / "make.log").string() + "' 2>&1").c_str()), 0)
      << read(work / "make.log");
  const auto after = finished_runs(runs);
  for (const auto& [raw, time] : before)
    EXPECT_TRUE(after.contains(raw) && after.at(raw) == time) << raw << " was redone";
  if (checkpointed) {
    EXPECT_NE(read(work / "make.log").find("resuming from the checkpoint"), std::string::npos)
        << "an interrupted run started afresh";
  }
  EXPECT_FALSE(any_checkpoint(runs)) << "a checkpoint outlived its finished run";
  // Beyond the seed: `make study-adhesion-range` shares flux-hematocrit's runs (the same scenes) and
  // runs only the 70 of its extended ladder (7 energies x 5 phi x 2 seeds), less the two that
  // viscosity-capillary has made already (Ca = 0.9, eps_bar = 36.81, phi = 0.4).
  const auto validated = finished_runs(runs);
  ASSERT_EQ(std::system((make + "study-adhesion-range > '" + (work / "range.log").string() + "' 2>&1").c_str()), 0)
      << read(work / "range.log");
  const auto ranged = finished_runs(runs);
  EXPECT_EQ(ranged.size(), validated.size() + 68);
  for (const auto& [raw, time] : validated)
    EXPECT_TRUE(ranged.contains(raw) && ranged.at(raw) == time) << raw << " was redone";
  const std::string range_claims = read(work / "figures" / "smoke" / "adhesion-range.md");
  for (int claim = 1; claim <= 6; ++claim)
    EXPECT_NE(range_claims.find("| " + std::to_string(claim) + " |"), std::string::npos) << "claim " << claim;
  EXPECT_EQ(range_claims.find("| 7 |"), std::string::npos) << range_claims;
  const nlohmann::json range_fit =
      nlohmann::json::parse(read(work / "fits" / "smoke" / "adhesion-range-hematocrit.json"));
  std::set<double> ca90_energies;
  for (const auto& g : range_fit["groups"])
    if (g["case"]["capillary"] == 90.0) ca90_energies.insert(g["case"]["adhesion_energy"].get<double>());
  EXPECT_EQ(ca90_energies, (std::set<double>{0, 132.55, 265.09, 530.18, 1060.37, 2120.74, 4241.48}));
  ASSERT_EQ(std::system((make + "study-adhesion-range --question > /dev/null 2>&1").c_str()), 0)
      << "a second make study-adhesion-range would redo work";
  for (const std::string& name : rbc::plot::figure_names())
    for (const char* ext : {".pdf", ".png"}) {
      if (name == "tradeoff") continue;  // made by `make study-tradeoff`, not by validate (unit_fit tests it)
      const fs::path f = work / "figures" / "smoke" / (name + ext);
      EXPECT_TRUE(fs::exists(f) && fs::file_size(f) > 1000) << f;
    }
  const std::string claims = read(work / "figures" / "smoke" / "validation.md");
  for (int claim = 1; claim <= 10; ++claim)
    EXPECT_NE(claims.find("| " + std::to_string(claim) + " |"), std::string::npos) << "claim " << claim;
  // Replicas (smoke: replicas.seeds = 2): the flux study ran each point twice, and its fit
  // pooled the two into one point per hematocrit.
  EXPECT_TRUE(fs::exists(runs / "ca25_lam1_eps0_phi0.3_seed2_reynolds1" / "avg.json"));
  const nlohmann::json fit = nlohmann::json::parse(read(work / "fits" / "smoke" / "flux-hematocrit-hematocrit.json"));
  bool found = false;
  for (const auto& g : fit["groups"]) {
    EXPECT_FALSE(g["case"].contains("seed")) << g["case"];
    if (g["case"]["capillary"] != 25.0 || g["case"]["adhesion_energy"] != 0.0) continue;
    found = true;
    EXPECT_EQ(g["data"].size(), 5u) << "not one point per hematocrit";
  }
  EXPECT_TRUE(found);
  // The closing summary names the figures made and lists them in the report's order: the seed's
  // figure 1 first, the validation figures last.
  const std::string listed = read(work / "figures" / "smoke" / "figures.txt");
  EXPECT_EQ(std::count(listed.begin(), listed.end(), '\n'), 17) << listed;
  EXPECT_EQ(listed.rfind("snapshots-lambda1.pdf\n", 0), 0u) << listed;
  EXPECT_TRUE(listed.ends_with("\nsingle-cell.pdf\n")) << listed;
  EXPECT_NE(read(work / "make.log").find("figures: 17 in "), std::string::npos) << read(work / "make.log");
  // Each figure names its profile in its corner (rbc-plot --profile, from every study's product).
  for (const char* figure : {"flux-hematocrit", "snapshots-lambda1", "single-cell"})
    EXPECT_NE(read(work / "figures" / "smoke" / "tables" / (std::string(figure) + ".preamble.gp")).find("'profile smoke'"),
              std::string::npos)
        << figure;
  const std::string html = read(work / "figures" / "smoke" / "index.html");
  EXPECT_NE(html.find("Cost of profile smoke"), std::string::npos);
  // The cost per study: a figure's study finished, a claim study's beside it (make validate does
  // not run its further seeds), every run once.
  EXPECT_NE(html.find("<tr><td>poiseuille</td><td>1</td><td>1</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<tr><td>shear-thinning</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("<tr><td>every run once</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("Table 1"), std::string::npos);
  // Every image and PDF the report links lies beside it, made (a broken link is a missing figure).
  std::size_t links = 0;
  for (const std::string attribute : {"src=\"", "href=\""})
    for (std::size_t at = html.find(attribute); at != std::string::npos; at = html.find(attribute, at + 1)) {
      const std::size_t from = at + attribute.size(), to = html.find('"', from);
      const std::string target = html.substr(from, to - from);
      if (target.find("://") != std::string::npos) continue;
      ++links;
      const fs::path file = work / "figures" / "smoke" / target;
      EXPECT_TRUE(fs::exists(file) && fs::file_size(file) > 1000) << "index.html links " << target;
    }
  EXPECT_GE(links, 2 * 17u);
  // Nothing is stale now: make has no simulation, fit or plot left to run.
  ASSERT_EQ(std::system((make + "validate --question > /dev/null 2>&1").c_str()), 0)
      << "a second make validate would redo work";
  // The smoke profile has no top-up: `make adaptive` ends after the seeds file appears empty,
  // having run nothing, and leaves nothing stale.
  ASSERT_EQ(std::system((make + "adaptive > '" + (work / "adaptive.log").string() + "' 2>&1").c_str()), 0)
      << read(work / "adaptive.log");
  EXPECT_EQ(read(work / "adaptive.log").find("rbc-simulate"), std::string::npos) << read(work / "adaptive.log");
  EXPECT_EQ(read(work / "runs" / "smoke" / "seeds.json"), "{\n  \"seeds\": {}\n}\n");
  EXPECT_EQ(std::system((make + "validate --question > /dev/null 2>&1").c_str()), 0);
  // Deleted results: a raw.h5 alone (to save disk) leaves its avg.json and what was made from it
  // standing; a run whose avg.json and raw.h5 are both gone is run again, that run alone, though
  // the figures made from it are newer than its init.h5.
  fs::remove(runs / "ca25_lam1_eps36.81_phi0.3_seed2_reynolds1" / "raw.h5");
  EXPECT_EQ(std::system((make + "validate --question > /dev/null 2>&1").c_str()), 0)
      << "a raw.h5 deleted beside its avg.json would be remade";
  const fs::path gone = runs / "ca25_lam1_eps0_phi0.3_seed2_reynolds1";
  fs::remove(gone / "avg.json");
  fs::remove(gone / "raw.h5");
  const Plan redo = dry_run(work, "validate", "--flux-runs");
  ASSERT_EQ(redo.simulations.size(), 1u) << redo.log;
  EXPECT_NE(redo.simulations[0].find((gone / "init.h5").string()), std::string::npos) << redo.simulations[0];
  // Made as a SLURM array task makes it (its avg.json the goal, no study read), the run keeps
  // its init.h5 and raw.h5, which Make would otherwise delete as intermediate.
  ASSERT_EQ(std::system((make + "'" + (gone / "avg.json").string() + "' > '" + (work / "one.log").string() + "' 2>&1").c_str()), 0)
      << read(work / "one.log");
  for (const char* kept : {"init.h5", "raw.h5", "avg.json"}) EXPECT_TRUE(fs::exists(gone / kept)) << kept;
  // Its progress line counts the runs of the goal, not of the whole profile.
  EXPECT_NE(read(work / "one.log").find("[1/1] ca25_lam1_eps0_phi0.3_seed2_reynolds1 "), std::string::npos)
      << read(work / "one.log");
  // A case directory deleted whole (scene and all): its study writes the scene again, and the
  // case alone is rerun.
  const fs::path whole = runs / "ca25_lam1_eps36.81_phi0.3_seed2_reynolds1";
  fs::remove_all(whole);
  const Plan rewritten = dry_run(work, "validate", "--flux-runs");
  EXPECT_TRUE(fs::exists(whole / "scene.toml"));
  ASSERT_EQ(rewritten.simulations.size(), 1u) << rewritten.log;
  EXPECT_NE(rewritten.simulations[0].find((whole / "init.h5").string()), std::string::npos) << rewritten.simulations[0];
  // `make archive` stores every finished run, and names an entry that no study names (a case
  // whose scene the profile has since changed) rather than keep it silently.
  const fs::path archive = work / "archive";
  fs::create_directories(archive / "ca25_lam1_eps99_phi0.3");
  ASSERT_EQ(std::system((make + "ARCHIVE='" + archive.string() + "' archive > '" + (work / "archive.log").string() + "' 2>&1").c_str()), 0)
      << read(work / "archive.log");
  EXPECT_TRUE(fs::exists(archive / "ca25_lam1_eps0_phi0.3_seed2_reynolds1" / "avg.json"));
  EXPECT_NE(read(work / "archive.log").find("no study of smoke names 1 of its cases (git rm them): ca25_lam1_eps99_phi0.3"),
            std::string::npos)
      << read(work / "archive.log");
  fs::remove_all(work);
}

/// The case names of a plan's simulations (runs/PROFILE/CASE/init.h5 on each line).
std::set<std::string> cases_of(const Plan& plan) {
  std::set<std::string> out;
  for (const std::string& line : plan.simulations) {
    const std::size_t to = line.find("/init.h5"), from = line.rfind('/', to - 1) + 1;
    out.insert(line.substr(from, to - from));
  }
  return out;
}

// `make study-shear-thinning` runs claim 7's points with four seeds at the profile's resolution,
// then judges claim 7 on those runs alone. Its points are viscosity-capillary's, scene for scene,
// so under any profile its first two seeds are that study's runs (the paper profile's cases,
// not a study of their own). Its 48 runs are minutes under the sanitizers, so this checks the
// wiring by a dry run; the judging is Claims.ShearThinningAndMergingAtHighCa.
TEST(MakeFigures, ShearThinningRunsViscosityCapillarysPointsWithFourSeedsAndJudgesClaimSevenOnThem) {
  const fs::path work = fresh_work("rbc_make_shear_thinning");
  const Plan plan = dry_run(work, "study-shear-thinning", "--capillary-runs");
  // lambda = 1: Ca 0.9, 9, 25, 90 without adhesion and Ca 0.9, 90 at eps_bar = 36.81; lambda = 10:
  // Ca 0.9, 90 at eps_bar = 0, 36.81 and 220.91 (Re = 0.4 where Ca = 0.9 meets 220.91); four
  // seeds each (the study's own, above smoke's two).
  EXPECT_EQ(plan.simulations.size(), 48u);
  EXPECT_EQ(count_with(plan.simulations, {"radius_lattice"}), 0u) << "a resolution of its own";
  EXPECT_EQ(count_with(plan.simulations, {"_eps220.91_phi0.4_", "_reynolds0.4/"}), 4u);
  expect_judged_alone(plan, "7", 48);
  EXPECT_NE(plan.validations[0].find("--accuracy study/profiles/smoke.toml"), std::string::npos) << plan.validations[0];
  const std::set<std::string> capillary = cases_of(dry_run(work, "study-viscosity-capillary", "viscosity-capillary"));
  std::size_t shared = 0;
  for (const std::string& name : cases_of(plan))
    if (name.find("_seed3") == std::string::npos && name.find("_seed4") == std::string::npos) {
      EXPECT_TRUE(capillary.contains(name)) << name << " is not one of viscosity-capillary's cases";
      ++shared;
    }
  EXPECT_EQ(shared, 24u);
  fs::remove_all(work);
}

// `make study-reversibility` runs claim 10's points with eight seeds at the profile's resolution,
// then judges claim 10 on those runs alone (a dry run, as above; the judging is
// Claims.BreakUpRates*). Its points are concentration-dense's, scene for scene.
TEST(MakeFigures, ReversibilityRunsConcentrationDensesPointsWithEightSeedsAndJudgesClaimTenOnThem) {
  const fs::path work = fresh_work("rbc_make_reversibility");
  const Plan plan = dry_run(work, "study-reversibility", "--dense-runs");
  // eps_bar = 0, 36.81 and 1060.37 at phi = 0.46, Ca = 25, eight seeds each (the study's own).
  EXPECT_EQ(plan.simulations.size(), 24u);
  EXPECT_EQ(count_with(plan.simulations, {"ca25_lam1_eps", "_phi0.46"}), 24u);
  EXPECT_EQ(count_with(plan.simulations, {"radius_lattice"}), 0u) << "a resolution of its own";
  // The baseline without adhesion, at this study's range (no sigma in its name: the default).
  EXPECT_EQ(count_with(plan.simulations, {"ca25_lam1_eps0_phi0.46"}), 8u);
  expect_judged_alone(plan, "10", 24);
  const std::set<std::string> dense = cases_of(dry_run(work, "study-concentration-dense", "concentration-dense"));
  for (const char* name : {"ca25_lam1_eps0_phi0.46_reynolds1", "ca25_lam1_eps36.81_phi0.46_seed2_reynolds1", "ca25_lam1_eps1060.37_phi0.46_reynolds1"}) {
    EXPECT_TRUE(cases_of(plan).contains(name)) << name;
    EXPECT_TRUE(dense.contains(name)) << name;
  }
  fs::remove_all(work);
}

// `make study-hematocrit-peak` adds phi = 0.35 and 0.43 to flux-hematocrit's Ca = 0.9 ladder and
// judges claims 1 and 2 on the seven hematocrits: its other points are flux-hematocrit's runs.
TEST(MakeFigures, HematocritPeakAddsTwoHematocritsAtCaPointNineAndJudgesClaimsOneAndTwo) {
  const fs::path work = fresh_work("rbc_make_hematocrit_peak");
  const Plan plan = dry_run(work, "study-hematocrit-peak", "--flux-runs");
  EXPECT_EQ(plan.simulations.size(), 56u);  // 7 phi x 4 eps_bar x 2 seeds
  EXPECT_EQ(count_with(plan.simulations, {"ca0.9_lam1_eps"}), 56u);
  expect_judged_alone(plan, "1 2", 56);
  const std::set<std::string> flux = cases_of(dry_run(work, "study-flux-hematocrit", "flux-hematocrit"));
  std::size_t shared = 0, new_phi = 0;
  for (const std::string& name : cases_of(plan)) {
    if (name.find("_phi0.35") != std::string::npos || name.find("_phi0.43") != std::string::npos) {
      ++new_phi;
      EXPECT_FALSE(flux.contains(name)) << name;
    } else {
      EXPECT_TRUE(flux.contains(name)) << name << " is not one of flux-hematocrit's cases";
      ++shared;
    }
  }
  EXPECT_EQ(new_phi, 16u);
  EXPECT_EQ(shared, 40u);
  fs::remove_all(work);
}

// `make study-bond-range` is reversibility with the adhesive range pinned at sigma = 4 l0: its runs
// are not reversibility's (the range is in their names and their scenes), and claim 10 is
// judged on them alone.
TEST(MakeFigures, BondRangeRunsReversibilityWithTheWiderRangeAndABaselineAndJudgesClaimTenOnIt) {
  const fs::path work = fresh_work("rbc_make_bond_range");
  const Plan plan = dry_run(work, "study-bond-range", "--dense-runs");
  EXPECT_EQ(plan.simulations.size(), 24u);
  EXPECT_EQ(count_with(plan.simulations, {"ca25_lam1_eps", "_phi0.46_sigma4_", "_radius_lattice15/"}), 24u);
  // The baseline without adhesion: the cluster sizes that the wider threshold alone gives.
  EXPECT_EQ(count_with(plan.simulations, {"ca25_lam1_eps0_phi0.46_sigma4_"}), 8u);
  const std::string scene =
      read(work / "runs" / "smoke" / "ca25_lam1_eps36.81_phi0.46_sigma4_seed8_reynolds1_radius_lattice15" / "scene.toml");
  EXPECT_NE(scene.find("sigma = 4.0"), std::string::npos) << scene;
  expect_judged_alone(plan, "10", 24);
  fs::remove_all(work);
}

// An unknown profile, figure or study is refused while the Makefile is read, with the list of
// valid ones, before anything is built (BUILD names no build: one would have to be configured).
TEST(MakeFigures, UnknownProfilesFiguresAndStudiesAreRefusedBeforeAnyBuild) {
  const fs::path work = fresh_work("rbc_make_refusals");
  const auto refused = [&](const std::string& args, const std::string& why, const std::string& lists) {
    const std::string log = (work / "refused.log").string();
    const std::string command = "env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL timeout 60 make -C '" RBC_SOURCE_DIR
                                "' --no-print-directory BUILD='" + (work / "no-build").string() + "' WORK='" +
                                work.string() + "' " + args + " > '" + log + "' 2>&1";
    EXPECT_NE(std::system(command.c_str()), 0) << args;
    const std::string out = read(log);
    EXPECT_NE(out.find(why), std::string::npos) << out;
    EXPECT_NE(out.find(lists), std::string::npos) << out;
    EXPECT_FALSE(fs::exists(work / "no-build")) << args << " began a build";
  };
  refused("figures PROFILE=bogus", "PROFILE=bogus: no such profile", "quick");
  refused("figure-bogus", "no figure bogus", "flux-hematocrit");
  refused("study-bogus", "no study bogus", "profile-choice");
  fs::remove_all(work);
}

// make verdicts judges the claims on the runs finished so far and runs nothing: where two of
// flux-hematocrit's cases and one of each study its claims table reads have finished, its fit
// reads its finished ones alone (the others' scenes as still to come), and the tables go to
// figures/smoke/so-far, apart from the complete study's. With none finished it says so in one
// line and fails.
TEST(MakeFigures, VerdictsReadTheRunsFinishedSoFarAndRunNothing) {
  const fs::path work = fresh_work("rbc_make_verdicts");
  const std::string make = smoke_make(work);
  ASSERT_EQ(std::system((make + "-n study-poiseuille > '" + (work / "expand.log").string() + "' 2>&1").c_str()), 0)
      << read(work / "expand.log");
  // A study's cases, from its fragment (NAME_CASES := DIR DIR ...).
  const auto cases_of = [&](const std::string& study) {
    std::istringstream fragment(read(work / "runs" / "smoke" / (study + ".mk")));
    std::vector<std::string> names;
    for (std::string line; std::getline(fragment, line);)
      if (line.starts_with(study + "_CASES := ")) {
        std::istringstream dirs(line.substr(line.find("= ") + 2));
        for (std::string dir; dirs >> dir;) names.push_back(fs::path(dir).filename().string());
      }
    return names;
  };
  // Finished: two of flux-hematocrit's cases and one of each other study its claims table reads.
  const std::vector<std::string> flux = cases_of("flux-hematocrit");
  ASSERT_GE(flux.size(), 2u);
  std::set<std::string> done{flux[0], flux[1]};
  for (const char* other : {"flux-hematocrit-lambda10", "concentration-dense", "viscosity-capillary"}) {
    const std::vector<std::string> names = cases_of(other);
    ASSERT_FALSE(names.empty()) << other;
    done.insert(names.front());
  }
  std::vector<fs::path> finished;
  for (const std::string& name : done) finished.push_back(work / "runs" / "smoke" / name);
  const auto in_flux = static_cast<std::size_t>(
      std::count_if(done.begin(), done.end(), [&](const std::string& n) { return std::find(flux.begin(), flux.end(), n) != flux.end(); }));
  // Before any run has finished: a one-line reason and a failure, nothing made.
  const std::string none = (work / "none.log").string();
  EXPECT_NE(std::system((make + "verdicts > '" + none + "' 2>&1").c_str()), 0);
  EXPECT_NE(read(none).find("verdicts: no claim's studies have finished runs yet"), std::string::npos) << read(none);
  EXPECT_FALSE(fs::exists(work / "fits" / "smoke" / "so-far"));
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  for (const fs::path& c : finished)
    for (const char* f : {"init.h5", "raw.h5", "avg.json"}) std::ofstream(c / f) << "x";
  const std::string log = (work / "plan.log").string();
  ASSERT_EQ(std::system((make + "-n verdicts > '" + log + "' 2>&1").c_str()), 0) << read(log);
  const std::string plan = read(log);
  EXPECT_EQ(plan.find("bin/rbc-simulate "), std::string::npos) << plan.substr(0, 2000);
  EXPECT_NE(plan.find("so-far/validation.md"), std::string::npos) << plan.substr(0, 2000);
  std::istringstream lines(plan);
  bool fitted = false;
  for (std::string line; std::getline(lines, line);) {
    if (line.find("rbc-fit hematocrit") == std::string::npos || line.find("/flux-hematocrit-hematocrit.json") == std::string::npos) continue;
    fitted = true;
    std::size_t files = 0;
    for (std::size_t at = line.find("avg.json"); at != std::string::npos; at = line.find("avg.json", at + 1)) ++files;
    EXPECT_EQ(files, in_flux) << line;
    EXPECT_NE(line.find(flux[0] + "/avg.json"), std::string::npos) << line;
    EXPECT_NE(line.find(flux[1] + "/avg.json"), std::string::npos) << line;
    EXPECT_NE(line.find("so-far"), std::string::npos) << line;
    // The others are named as still to come, so that the fit leaves out the groups they complete.
    std::size_t pending = 0;
    for (std::size_t at = line.find("/scene.toml"); at != std::string::npos; at = line.find("/scene.toml", at + 1)) ++pending;
    EXPECT_EQ(pending, flux.size() - in_flux) << line;
    EXPECT_NE(line.find(flux[2] + "/scene.toml"), std::string::npos) << line;
  }
  EXPECT_TRUE(fitted) << plan.substr(0, 2000);
  fs::remove_all(work);
}

// On a tree of finished runs (every case's files in place, newer than its scene), `make -n` of
// any study's products or any figure plans no simulation, even with a newer simulator: each
// product reads the runs it names. A newer judge remakes the claims table.
TEST(MakeFigures, OnFinishedRunsNoProductPlansASimulation) {
  const fs::path work = fresh_work("rbc_make_no_rerun");
  const std::string make = smoke_make(work);
  std::vector<std::string> studies;
  for (const auto& e : fs::directory_iterator(fs::path(RBC_SOURCE_DIR) / "study"))
    if (e.path().extension() == ".toml" && e.path().stem() != "table1") studies.push_back(e.path().stem().string());
  std::sort(studies.begin(), studies.end());
  ASSERT_GE(studies.size(), 20u);
  // Expand every study (make -n still remakes the fragments, and with them the scenes).
  ASSERT_EQ(std::system((make + "-n study-poiseuille > '" + (work / "expand.log").string() + "' 2>&1").c_str()), 0)
      << read(work / "expand.log");
  std::size_t cases = 0;
  for (const auto& e : fs::directory_iterator(work / "runs" / "smoke"))
    if (e.is_directory()) {
      ++cases;
      for (const char* f : {"init.h5", "raw.h5", "avg.json", "extract.h5"}) std::ofstream(e.path() / f) << "x";
    }
  EXPECT_GT(cases, 300u);
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  for (const auto& e : fs::directory_iterator(work / "runs" / "smoke"))
    if (e.is_directory())
      for (const char* f : {"init.h5", "raw.h5", "avg.json", "extract.h5"})  // in the order the stages make them
        fs::last_write_time(e.path() / f, fs::last_write_time(e.path() / "scene.toml") + std::chrono::seconds(
                                                  std::string(f) == "init.h5" ? 1 : std::string(f) == "raw.h5" ? 2 : 3));
  std::vector<std::string> goals;
  for (const std::string& s : studies) goals.push_back("study-" + s);
  for (const std::string& f : rbc::plot::figure_names())
    if (f != "tradeoff" && f != "adhesion-range") goals.push_back("figure-" + f);
  for (const std::string& goal : goals) {
    const std::string log = (work / "plan.log").string();
    // (-W: as if the simulator were newer than every run: new code reruns no finished case)
    EXPECT_EQ(std::system((make + "-n -W '" RBC_BUILD_DIR "/bin/rbc-simulate' " + goal + " > '" + log + "' 2>&1").c_str()), 0)
        << goal << "\n" << read(log);
    const std::string plan = read(log);
    EXPECT_EQ(plan.find("bin/rbc-simulate "), std::string::npos) << goal << " plans a simulation:\n" << plan.substr(0, 2000);
  }
  // A claims table newer than its fit and runs stands, until its judge is newer.
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  fs::create_directories(work / "fits" / "smoke");
  fs::create_directories(work / "figures" / "smoke");
  std::ofstream(work / "fits" / "smoke" / "hematocrit-peak-hematocrit.json") << "x";
  std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::ofstream(work / "figures" / "smoke" / "hematocrit-peak.md") << "x";
  const std::string log = (work / "plan.log").string();
  for (const bool newer_judge : {false, true}) {
    const std::string what_if = newer_judge ? "-W '" RBC_BUILD_DIR "/bin/rbc-validate' " : "";
    ASSERT_EQ(std::system((make + "-n " + what_if + "study-hematocrit-peak > '" + log + "' 2>&1").c_str()), 0) << read(log);
    EXPECT_EQ(read(log).find("bin/rbc-validate ") != std::string::npos, newer_judge) << read(log);
  }
  // A seed added to one of its points (seeds.json, as make top-up writes it) whose run is there
  // already, older than the table (restored from the archive, or run for another study): the
  // table's case list changed, so the table and its fit are remade, and nothing is simulated.
  // (smoke allows no top-up: the same profile with max_seeds = 3, older than every product.)
  std::string first;
  {
    std::istringstream fragment(read(work / "runs" / "smoke" / "hematocrit-peak.mk"));
    for (std::string line; std::getline(fragment, line);)
      if (line.starts_with("hematocrit-peak_CASES := ")) first = fs::path(line.substr(25, line.find(' ', 25) - 25)).filename().string();
  }
  ASSERT_FALSE(first.empty());
  const fs::path profile = work / "smoke.toml";
  std::ofstream(profile) << read(fs::path(RBC_SOURCE_DIR) / "study" / "profiles" / "smoke.toml") << "max_seeds = 3\ntarget_error = 0.04\n";
  fs::last_write_time(profile, fs::last_write_time(work / "runs" / "smoke" / first / "scene.toml") - std::chrono::hours(1));
  const std::string topped = make + "PROFILE_FILE='" + profile.string() + "' ";
  ASSERT_EQ(std::system((topped + "-n study-hematocrit-peak > '" + log + "' 2>&1").c_str()), 0) << read(log);
  EXPECT_EQ(read(log).find("bin/rbc-validate "), std::string::npos) << read(log);  // the same cases: nothing stale
  std::ofstream(work / "runs" / "smoke" / "seeds.json") << "{\"seeds\": {\"" << first << "\": 3}}\n";
  ASSERT_EQ(std::system((topped + "-n study-poiseuille > '" + log + "' 2>&1").c_str()), 0) << read(log);  // expands it
  std::size_t added = 0;
  for (const auto& e : fs::directory_iterator(work / "runs" / "smoke"))
    if (e.is_directory() && !fs::exists(e.path() / "avg.json")) {  // its run, made long before the table
      ++added;
      fs::last_write_time(e.path() / "scene.toml", fs::last_write_time(profile));
      int k = 0;
      for (const char* f : {"init.h5", "raw.h5", "avg.json", "extract.h5"}) {
        std::ofstream(e.path() / f) << "x";
        fs::last_write_time(e.path() / f, fs::last_write_time(profile) + std::chrono::seconds(++k));
      }
    }
  EXPECT_EQ(added, 1u);
  ASSERT_EQ(std::system((topped + "-n study-hematocrit-peak > '" + log + "' 2>&1").c_str()), 0) << read(log);
  EXPECT_NE(read(log).find("bin/rbc-validate "), std::string::npos) << read(log);
  EXPECT_NE(read(log).find("bin/rbc-fit hematocrit "), std::string::npos) << read(log);
  EXPECT_EQ(read(log).find("bin/rbc-simulate "), std::string::npos) << read(log);
  fs::remove_all(work);
}

}  // namespace
