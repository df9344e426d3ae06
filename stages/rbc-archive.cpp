// rbc-archive: the results archive (lib/io/archive.hpp).
//   rbc-archive restore ARCHIVED/avg.json --scene runs/P/CASE/scene.toml -o runs/P/CASE/avg.json
//       an archived average in place of a run, once its results version and scene are checked;
//       ARCHIVED/extract.h5 and field.h5 likewise (checked by the avg.json beside them and
//       their own scene)
//   rbc-archive extract runs/P/CASE/raw.h5 -o runs/P/CASE/extract.h5
//       what the membrane figures read of a run (lib/io/figure_extract.hpp)
//   rbc-archive field runs/P/CASE/raw.h5 -o runs/P/CASE/field.h5
//       what the streamlines read of a run: its last field and the membranes beside it
//   rbc-archive store runs/P/CASE results/P
//       a finished case into the archive (avg.json, scene.toml, and extract.h5 and field.h5 if
//       made); an entry already there is kept, and one that differs is reported
//   rbc-archive compare A.json B.json
//       exit 0 if two averages agree in every field but cost and provenance, else 1 and the list
//   rbc-archive tally --runs runs/P --archive results/P --profile P STUDY=CASE,CASE... [-o cost.md]
//       per study, its runs finished (in runs/P or the archive), those stopped on a guard, and
//       what they cost (study/cost.hpp)
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "io/archive.hpp"
#include "io/figure_extract.hpp"
#include "io/provenance.hpp"
#include "io/text_file.hpp"
#include "io/run_files.hpp"
#include "results/average_file.hpp"
#include "io/json_file.hpp"
#include "io/output_file.hpp"
#include "run/stage.hpp"
#include "study/cost.hpp"
#include "units/scene.hpp"

namespace fs = std::filesystem;

namespace {

void copy_file_whole(const fs::path& from, const fs::path& to) {
  rbc::io::OutputFile out(to.string(), false);
  fs::copy_file(from, out.partial(), fs::copy_options::overwrite_existing);
  out.commit();
}

// An average as this build writes it (the schema key, number forms): two files compare by their
// fields, not by how they were written.
nlohmann::json canonical_average(const fs::path& path) {
  return rbc::results::to_json(rbc::results::read_average(path.string()));
}

std::string canonical_scene(const std::string& text, const std::string& origin) {
  return rbc::units::to_toml(rbc::units::parse_scene(text, origin));
}

// An archived extract is of the scene asked for and of the archived average beside it, which
// carries the results version.
void check_extract(const fs::path& extract, const std::string& scene_text) {
  const fs::path avg = extract.parent_path() / "avg.json";
  if (!fs::exists(avg)) throw std::invalid_argument(extract.string() + ": no avg.json beside it in the archive");
  rbc::io::check_archived(rbc::io::read_json_file(avg.string()), scene_text, avg.string());
  const rbc::io::RawSeries e = rbc::io::read_raw(extract.string());
  if (canonical_scene(e.header.scene_text, extract.string()) != canonical_scene(scene_text, "the scene asked for"))
    throw std::invalid_argument(extract.string() + ": of another scene than the one asked for (stale; delete it to rerun)");
}

// STUDY=CASE,CASE,...: a study's cases, each looked for in runs/ and then in the archive.
rbc::study::StudyRuns study_runs(const std::string& arg, const fs::path& runs, const fs::path& archive) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == arg.size())
    throw std::invalid_argument("\"" + arg + "\" is not STUDY=CASE,CASE,...");
  rbc::study::StudyRuns s{arg.substr(0, eq), {}};
  std::stringstream names(arg.substr(eq + 1));
  for (std::string name; std::getline(names, name, ',');) {
    if (name.empty()) continue;
    rbc::study::CaseCost c{name, false, std::nullopt, fs::exists(runs / name / "raw.h5.failed"), "", "", "", 0, std::nullopt};
    for (const fs::path& where : {runs / name / "scene.toml", archive / name / "scene.toml"}) {
      if (!fs::exists(where)) continue;
      const rbc::study::RunKeys keys = rbc::study::run_keys(rbc::units::read_scene_file(where.string()));
      c.point = keys.point;
      c.numerics = keys.numerics;
      c.numerics_at_re1 = keys.numerics_at_re1;
      c.reynolds = keys.reynolds;
      c.panel = keys.panel;
      break;
    }
    for (const fs::path& where : {runs / name / "avg.json", archive / name / "avg.json"}) {
      if (!fs::exists(where)) continue;
      c.finished = true;
      c.cost = rbc::results::read_average(where.string()).cost;
      break;
    }
    s.cases.push_back(std::move(c));
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The results archive: restore an archived case, extract what a run's figures draw, store a finished case, compare two averages, tally a profile's cost."};
  app.require_subcommand(1);
  std::string archived, scene, out, run_dir, archive_dir, a, b;
  bool overwrite = false;
  CLI::App* restore = app.add_subcommand("restore", "an archived avg.json, extract.h5 or field.h5 in place of its run's");
  restore->add_option("archived", archived, "results/PROFILE/CASE/avg.json (or extract.h5, field.h5)")->required()->check(CLI::ExistingFile);
  restore->add_option("--scene", scene, "the scene asked for now (runs/PROFILE/CASE/scene.toml)")->required()->check(CLI::ExistingFile);
  restore->add_option("-o,--output", out, "the file to write (runs/PROFILE/CASE/...)")->required();
  restore->add_flag("--overwrite", overwrite, "replace an existing output");
  std::string raw;
  CLI::App* extract = app.add_subcommand("extract", "what the membrane figures read of a run");
  extract->add_option("raw", raw, "runs/PROFILE/CASE/raw.h5")->required()->check(CLI::ExistingFile);
  extract->add_option("-o,--output", out, "extract.h5 to write")->required();
  extract->add_flag("--overwrite", overwrite, "replace an existing output");
  CLI::App* field = app.add_subcommand("field", "what the streamlines read of a run: its last field and the membranes beside it");
  field->add_option("raw", raw, "runs/PROFILE/CASE/raw.h5")->required()->check(CLI::ExistingFile);
  field->add_option("-o,--output", out, "field.h5 to write")->required();
  field->add_flag("--overwrite", overwrite, "replace an existing output");
  CLI::App* store = app.add_subcommand("store", "a finished case into the archive");
  store->add_option("run", run_dir, "runs/PROFILE/CASE (with avg.json and scene.toml)")->required()->check(CLI::ExistingDirectory);
  store->add_option("archive", archive_dir, "results/PROFILE")->required();
  CLI::App* cmp = app.add_subcommand("compare", "two averages, cost and provenance aside");
  cmp->add_option("a", a, "avg.json")->required()->check(CLI::ExistingFile);
  cmp->add_option("b", b, "avg.json")->required()->check(CLI::ExistingFile);
  std::string runs_dir, profile;
  std::vector<std::string> study_args;
  CLI::App* tally = app.add_subcommand("tally", "per study, its runs finished and what they cost");
  tally->add_option("studies", study_args, "STUDY=CASE,CASE,... (case folder names)")->required();
  tally->add_option("--runs", runs_dir, "runs/PROFILE")->required();
  tally->add_option("--archive", archive_dir, "results/PROFILE (where a case not in runs/ may be)")->required();
  tally->add_option("--profile", profile, "the profile's name")->required();
  tally->add_option("-o,--output", out, "Markdown file to write (default: the standard output)");
  tally->add_flag("--overwrite", overwrite, "replace an existing output");
  int status = 0;
  const int rc = rbc::run::stage_main("rbc-archive", argc, argv, app, [&] {
    if (*restore) {
      if (fs::path(archived).extension() == ".h5") check_extract(archived, rbc::io::read_text_file(scene));
      else rbc::io::check_archived(rbc::io::read_json_file(archived), rbc::io::read_text_file(scene), archived);
      rbc::io::OutputFile output(out, overwrite);
      fs::copy_file(archived, output.partial(), fs::copy_options::overwrite_existing);
      output.commit();
    } else if (*extract || *field) {
      const rbc::io::RawSeries run = rbc::io::read_raw(raw);
      const rbc::io::RawSeries part = *extract ? rbc::io::figure_extract(run) : rbc::io::field_extract(run);
      rbc::io::Provenance p = rbc::io::provenance(argc, argv);
      p.version = run.simulated_by;  // the extract's numbers are the run's
      p.populations = run.populations;
      rbc::io::OutputFile output(out, overwrite);
      rbc::io::write_raw(output.partial(), part, p);
      output.commit();
    } else if (*store) {
      const fs::path from(run_dir), entry = fs::path(archive_dir) / from.filename();
      const nlohmann::json avg = rbc::io::read_json_file((from / "avg.json").string());
      rbc::io::check_archived(avg, rbc::io::read_text_file((from / "scene.toml").string()), (from / "avg.json").string());
      const std::vector<std::string> parts = {"extract.h5", "field.h5"};
      if (fs::exists(entry / "avg.json")) {
        const auto d = rbc::io::differing_fields(canonical_average(from / "avg.json"), canonical_average(entry / "avg.json"));
        if (!d.empty()) {
          std::cerr << "rbc-archive: " << entry.string() << " kept; the run's averages differ in " << d.front() << "\n";
          return;
        }
        // The same averages: a figure's part made since is added to the entry.
        for (const std::string& f : parts)
          if (fs::exists(from / f) && !fs::exists(entry / f)) {
            copy_file_whole(from / f, entry / f);
            std::cout << (entry / f).string() << "\n";
          }
        return;
      }
      fs::create_directories(entry);
      copy_file_whole(from / "scene.toml", entry / "scene.toml");
      copy_file_whole(from / "avg.json", entry / "avg.json");
      for (const std::string& f : parts)
        if (fs::exists(from / f)) copy_file_whole(from / f, entry / f);
      std::cout << entry.string() << "\n";
    } else if (*tally) {
      std::vector<rbc::study::StudyRuns> studies;
      for (const std::string& arg : study_args) studies.push_back(study_runs(arg, runs_dir, archive_dir));
      const std::string table = rbc::study::cost_table(profile, studies);
      if (out.empty()) {
        std::cout << table;
        return;
      }
      rbc::io::OutputFile output(out, overwrite);
      std::ofstream(output.partial()) << table;
      output.commit();
    } else {
      const auto d = rbc::io::differing_fields(canonical_average(a), canonical_average(b));
      for (const std::string& f : d) std::cout << f << "\n";
      status = d.empty() ? 0 : 1;
    }
  });
  return rc ? rc : status;
}
