// The results archive: a finished case stored, restored in place of its run, refused when
// stale (another results version, another scene, no provenance), and a rerun compared with it.
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>

#include "io/archive.hpp"
#include "io/figure_extract.hpp"
#include "io/run_files.hpp"
#include "pipeline_fixture.hpp"

namespace rbc::pipeline {
namespace {

TEST_F(Pipeline, ArchiveStoresRestoresAndRefusesStaleEntries) {
  const std::string profile = write("tiny.toml", "[numerics]\nradius_lattice = 3.0\n[run]\nstrain = 0.3\noutput_every = 0.01\n");
  ASSERT_EQ(run("rbc-study", "'" + source("study/poiseuille.toml") + "' --profile " + profile + " --runs runs").status, 0);
  const std::string c = "runs/ca25_lam1_eps0_phi0";
  ASSERT_EQ(run("rbc-init", c + "/scene.toml -o " + c + "/init.h5").status, 0);
  ASSERT_EQ(run("rbc-simulate", c + "/init.h5 -o " + c + "/raw.h5 --progress-every 0").status, 0);
  ASSERT_EQ(run("rbc-average", c + "/raw.h5 -o " + c + "/avg.json").status, 0);
  const std::string original = read(c + "/avg.json");
  const auto avg = nlohmann::json::parse(original);
  EXPECT_EQ(avg["provenance"]["results_version"], io::results_version);
  EXPECT_EQ(avg["provenance"]["scene_digest"], io::scene_digest(read(c + "/scene.toml")));

  ASSERT_EQ(run("rbc-archive", "store " + c + " results").status, 0);
  const std::string entry = "results/ca25_lam1_eps0_phi0";
  EXPECT_EQ(read(entry + "/avg.json"), read(c + "/avg.json"));
  EXPECT_EQ(read(entry + "/scene.toml"), read(c + "/scene.toml"));
  // Restored in place of the run, to the byte.
  ASSERT_EQ(run("rbc-archive", "restore " + entry + "/avg.json --scene " + c + "/scene.toml -o restored.json").status, 0);
  EXPECT_EQ(read("restored.json"), read(c + "/avg.json"));
  // A rerun of the same scene equals the archive but for cost and provenance.
  ASSERT_EQ(run("rbc-simulate", c + "/init.h5 -o again.h5 --progress-every 0").status, 0);
  ASSERT_EQ(run("rbc-average", "again.h5 -o again.json").status, 0);
  EXPECT_EQ(run("rbc-archive", "compare " + entry + "/avg.json again.json").status, 0);
  // A changed number is found and named.
  nlohmann::json changed = avg;
  changed["flux_ratio"]["mean"] = 0.5;
  write("changed.json", changed.dump());
  const Result differs = run("rbc-archive", "compare " + entry + "/avg.json changed.json");
  EXPECT_EQ(differs.status, 1);
  EXPECT_NE(differs.out.find("flux_ratio.mean"), std::string::npos) << differs.out;

  // Stale entries are refused with a one-line reason, and nothing is written.
  const auto refused = [&](const nlohmann::json& archived, const std::string& why) {
    write("stale.json", archived.dump());
    const Result r = run("rbc-archive", "restore stale.json --scene " + c + "/scene.toml -o out.json");
    EXPECT_EQ(r.status, 1) << why;
    EXPECT_NE(r.err.find(why), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(fs::exists(dir / "out.json"));
  };
  nlohmann::json old = avg;
  old["provenance"]["results_version"] = io::results_version - 1;
  refused(old, "stale, results version");
  nlohmann::json other = avg;
  other["provenance"]["scene_digest"] = "0123456789abcdef";
  refused(other, "another scene");
  nlohmann::json bare = avg;
  bare.erase("provenance");
  refused(bare, "no provenance");
  // An entry already archived is kept, and a differing run is reported, not written over it.
  write(c + "/avg.json", changed.dump());
  const Result kept = run("rbc-archive", "store " + c + " results");
  EXPECT_EQ(kept.status, 0);
  EXPECT_NE(kept.err.find("kept"), std::string::npos) << kept.err;
  EXPECT_EQ(read(entry + "/avg.json"), original);

  // The tally finds a case in runs/ or else in the archive, counts one stopped on a guard, and
  // sums the cost each recorded.
  fs::create_directories(dir / "runs" / "stopped");
  write("runs/stopped/raw.h5.failed", "step 12: a node moved 0.6 lattice units");
  fs::rename(dir / c / "avg.json", dir / "kept.json");
  const Result t = run("rbc-archive", "tally --runs runs --archive results --profile tiny s=ca25_lam1_eps0_phi0,stopped,absent");
  ASSERT_EQ(t.status, 0) << t.err;
  const double hours = avg["cost"]["cpu_seconds"].get<double>() / 3600;
  EXPECT_NE(t.out.find(fmt::format("| s | 3 | 1 | 1 | {:.3g} |", hours)), std::string::npos) << t.out;
}

// What the membrane and field figures read of a run goes into the archive beside its averages:
// the membrane snapshots a figure draws, no field and no channel time series; the streamlines'
// part beside it holds the last field and the membranes nearest it. A figure is drawn from
// each, and each is restored only for the scene it was made of.
std::string only_case(const fs::path& runs) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(runs))
    if (e.is_directory()) names.push_back(e.path().filename().string());
  if (names.size() != 1) throw std::runtime_error("expected one case in " + runs.string());
  return names.front();
}

TEST_F(Pipeline, ArchiveKeepsTheFiguresExtractOfARun) {
  const std::string profile = write("tiny.toml", "[numerics]\nradius_lattice = 5.0\n[run]\nstrain = 0.2\n"
                                                 "output_every = 0.01\nsnapshot_every = 0.02\nfield_every = 0.1\n");
  ASSERT_EQ(run("rbc-study", "'" + source("study/schematic.toml") + "' --profile " + profile + " --runs runs").status, 0);
  const std::string c = "runs/" + only_case(dir / "runs");
  ASSERT_EQ(run("rbc-init", c + "/scene.toml -o " + c + "/init.h5").status, 0);
  ASSERT_EQ(run("rbc-simulate", c + "/init.h5 -o " + c + "/raw.h5 --progress-every 0").status, 0);
  ASSERT_EQ(run("rbc-average", c + "/raw.h5 -o " + c + "/avg.json").status, 0);
  ASSERT_EQ(run("rbc-archive", "extract " + c + "/raw.h5 -o " + c + "/extract.h5").status, 0);
  const io::RawSeries raw = io::read_raw((dir / c / "raw.h5").string());
  const io::RawSeries extract = io::read_raw((dir / c / "extract.h5").string());
  ASSERT_GE(raw.field_strain.size(), 2u);
  // Of the 11 membrane snapshots, those a figure draws for one, two or three times side by side
  // (the same strains from the extract as from the run, with the same nodes); nothing else.
  ASSERT_EQ(raw.snapshot_strain.size(), 11u);
  const auto strains = [](const io::RawSeries& r, std::size_t n) {
    std::vector<double> out;
    for (const std::size_t s : io::drawn_snapshots(r.snapshot_strain, n)) out.push_back(r.snapshot_strain[s]);
    return out;
  };
  for (std::size_t n = 1; n <= io::most_drawn_times; ++n) EXPECT_EQ(strains(extract, n), strains(raw, n)) << n;
  EXPECT_EQ(extract.snapshot_strain, (std::vector<double>{raw.snapshot_strain[3], raw.snapshot_strain[5],
                                                          raw.snapshot_strain[7], raw.snapshot_strain[10]}));
  const std::size_t block = raw.snapshot_nodes.size() / raw.snapshot_strain.size();
  for (std::size_t k = 0; k < extract.snapshot_strain.size(); ++k) {
    const std::size_t s = static_cast<std::size_t>(
        std::find(raw.snapshot_strain.begin(), raw.snapshot_strain.end(), extract.snapshot_strain[k]) - raw.snapshot_strain.begin());
    EXPECT_TRUE(std::equal(extract.snapshot_nodes.begin() + static_cast<std::ptrdiff_t>(k * block),
                           extract.snapshot_nodes.begin() + static_cast<std::ptrdiff_t>((k + 1) * block),
                           raw.snapshot_nodes.begin() + static_cast<std::ptrdiff_t>(s * block)))
        << k;
  }
  EXPECT_TRUE(extract.field_strain.empty());
  EXPECT_TRUE(extract.field_velocity_x.empty());
  EXPECT_EQ(extract.rows(), 0u);
  // The streamlines' part: the last field, whole, and the snapshot nearest it (the last, here).
  ASSERT_EQ(run("rbc-archive", "field " + c + "/raw.h5 -o " + c + "/field.h5").status, 0);
  const io::RawSeries field = io::read_raw((dir / c / "field.h5").string());
  EXPECT_EQ(field.field_strain, std::vector<double>{raw.field_strain.back()});
  EXPECT_EQ(field.fields(0).velocity_x, raw.fields(raw.field_strain.size() - 1).velocity_x);
  EXPECT_EQ(field.fields(0).inside, raw.fields(raw.field_strain.size() - 1).inside);
  EXPECT_EQ(field.snapshot_strain, std::vector<double>{raw.snapshot_strain.back()});
  EXPECT_TRUE(std::equal(field.snapshot_nodes.begin(), field.snapshot_nodes.end(),
                         raw.snapshot_nodes.end() - static_cast<std::ptrdiff_t>(field.snapshot_nodes.size())));
  EXPECT_EQ(field.rows(), 0u);
  EXPECT_EQ(field.simulated_by, raw.simulated_by);
  EXPECT_EQ(extract.simulated_by, raw.simulated_by);
  EXPECT_LT(fs::file_size(dir / c / "extract.h5"), fs::file_size(dir / c / "raw.h5"));
  EXPECT_EQ(run("rbc-plot", "schematic " + c + "/extract.h5 --script '" + source("figures/schematic.gp") +
                                "' -o schematic.pdf").status, 0);

  ASSERT_EQ(run("rbc-archive", "store " + c + " results").status, 0);
  const std::string entry = "results/" + only_case(dir / "runs");
  ASSERT_TRUE(fs::exists(dir / entry / "extract.h5"));
  ASSERT_TRUE(fs::exists(dir / entry / "field.h5"));
  ASSERT_EQ(run("rbc-archive", "restore " + entry + "/field.h5 --scene " + c + "/scene.toml -o restored-field.h5").status, 0);
  EXPECT_EQ(read("restored-field.h5"), read(c + "/field.h5"));
  ASSERT_EQ(run("rbc-archive", "restore " + entry + "/extract.h5 --scene " + c + "/scene.toml -o restored.h5").status, 0);
  EXPECT_EQ(read("restored.h5"), read(c + "/extract.h5"));
  // Of another scene: refused, nothing written.
  std::string text = read(c + "/scene.toml");
  text.replace(text.find("seed = 1"), 8, "seed = 2");
  write("other.toml", text);
  const Result r = run("rbc-archive", "restore " + entry + "/extract.h5 --scene other.toml -o out.h5");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("another scene"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out.h5"));
}

}  // namespace
}  // namespace rbc::pipeline
