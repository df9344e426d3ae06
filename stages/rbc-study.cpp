// rbc-study STUDY.toml --profile P.toml --runs DIR : one scene.toml per case of a study; with
// --make, a Make fragment of its cases and the rules of what it makes (study/products.hpp).
// A scene file is rewritten only when its content changes, so Make reruns exactly the cases
// whose physics changed. With --seeds FILE the points FILE names run its number of seeds;
// --top-up instead writes no scenes but adds to FILE the points whose finished seeds disagree
// beyond the profile's target_error, or that the claims ask more of (--asks, rbc-validate's),
// within max_seeds (study/top_up.hpp), one line per point on stdout.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "io/text_file.hpp"
#include "results/seed_ask_file.hpp"
#include "run/stage.hpp"
#include "study/products.hpp"
#include "study/study.hpp"
#include "study/top_up.hpp"

namespace fs = std::filesystem;

namespace {

// Studies share cases (velocity- and viscosity-hematocrit are the runs of flux-hematocrit), and
// `make -j` expands them at once: each process writes its own partial file, so no writer renames
// or truncates another's, and the rename puts one whole file in place (the same text from each).
void write_atomically(const fs::path& p, const std::string& text) {
  const fs::path partial = p.string() + ".partial." + std::to_string(::getpid());
  try {
    std::ofstream out(partial);
    out << text;
    out.close();
    if (!out) throw std::runtime_error(partial.string() + ": cannot write");
    fs::rename(partial, p);
  } catch (...) {
    std::error_code ignored;  // a failed write or rename leaves nothing behind
    fs::remove(partial, ignored);
    throw;
  }
}

void write_if_changed(const fs::path& p, const std::string& text) {
  if (fs::exists(p) && rbc::io::read_text_file(p.string()) == text) return;
  write_atomically(p, text);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Expands a study under a profile into one scene.toml per case."};
  std::string study_path, profile, runs, make_fragment, cases_file, seeds_file;
  std::vector<std::string> ask_files;
  bool top_up = false;
  app.add_option("study", study_path, "study file (study/<figure>.toml)")
      ->required()->check(CLI::ExistingFile);
  app.add_option("--profile", profile, "profile file (study/profiles/<name>.toml)")
      ->required()->check(CLI::ExistingFile);
  app.add_option("--runs", runs, "directory of the profile's cases (runs/<profile>)")->required();
  app.add_option("--make", make_fragment,
                 "also write a Make fragment: <study>_CASES and the rules of the study's products (always rewritten)");
  app.add_option("--cases", cases_file,
                 "also write the case directories, one a line, only when they change: what the products "
                 "depend on, so that a case added or dropped remakes them even where its files are older");
  app.add_option("--seeds", seeds_file,
                 "seeds per point beyond the profile's (runs/<profile>/seeds.json; may be absent)");
  app.add_flag("--top-up", top_up,
               "write no scenes: add to --seeds the points whose finished seeds need more");
  app.add_option("--asks", ask_files, "with --top-up: the claims' seed asks (rbc-validate --asks) to grant as well")
      ->check(CLI::ExistingFile);
  return rbc::run::stage_main("rbc-study", argc, argv, app, [&] {
    if (top_up && (seeds_file.empty() || !make_fragment.empty() || !cases_file.empty()))
      throw std::invalid_argument("--top-up needs --seeds and takes no --make or --cases");
    if (!ask_files.empty() && !top_up) throw std::invalid_argument("--asks goes with --top-up");
    std::vector<rbc::results::SeedAsk> asks;
    for (const std::string& f : ask_files)
      for (const rbc::results::SeedAsk& a : rbc::results::read_seed_asks(f)) asks.push_back(a);
    rbc::study::ExtraSeeds extra;
    if (!seeds_file.empty() && fs::exists(seeds_file))
      extra = rbc::study::parse_extra_seeds(rbc::io::read_text_file(seeds_file), seeds_file);
    const rbc::study::Study study = rbc::study::expand(study_path, profile, extra);
    if (top_up) {
      for (const auto& t : rbc::study::top_up(study, runs, extra, asks)) {
        if (!t.granted)
          std::cout << fmt::format("{}: claim {} asks {} seeds, beyond max_seeds {}: not granted\n", t.point, t.claim, t.to,
                                   study.replicas.max_seeds);
        else if (t.claim > 0)
          std::cout << fmt::format("{}: {} -> {} seeds (claim {} asks them)\n", t.point, t.from, t.to, t.claim);
        else
          std::cout << fmt::format("{}: {} -> {} seeds (Qc/Q0 pooled error {:.1f} %)\n", t.point, t.from, t.to,
                                   100 * t.relative_error);
      }
      write_if_changed(seeds_file, rbc::study::extra_seeds_text(extra));
      return;
    }
    std::string list, lines;
    for (const auto& c : study.cases) {
      const fs::path dir = fs::path(runs) / c.name;
      fs::create_directories(dir);
      write_if_changed(dir / "scene.toml",
                       "# written by rbc-study: edit the study or profile, not this file\n" +
                           c.scene_text);
      list += " " + dir.string();
      lines += dir.string() + "\n";
      std::cout << dir.string() << "\n";
    }
    if (!cases_file.empty()) write_if_changed(cases_file, lines);
    if (!make_fragment.empty()) {
      write_atomically(make_fragment, "# written by rbc-study from " + study_path + "\n" +
                                          study.name + "_CASES :=" + list + "\n" +
                                          rbc::study::product_rules(study.name, rbc::study::read_products(study_path)));
    }
  });
}
