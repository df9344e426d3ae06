#include "study/products.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <set>
#include <stdexcept>
#include <toml++/toml.h>

namespace rbc::study {
namespace {

[[noreturn]] void fail(const std::string& why) { throw std::invalid_argument(why); }

// The stages a product is made by (the others make runs, not products).
const std::set<std::string>& product_stages() {
  static const std::set<std::string> s{"rbc-fit", "rbc-plot", "rbc-validate", "rbc-report"};
  return s;
}

struct Expanded {
  std::string recipe;                      ///< the command with Make references in place
  std::vector<std::string> prerequisites;  ///< secondary-expansion text ($$)
  std::set<std::string> studies;           ///< the studies whose runs or fits it reads
};

// "a:b:c" -> {"a", "b", "c"}
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = s.find(':', start);
    out.push_back(s.substr(start, colon - start));
    if (colon == std::string::npos) return out;
    start = colon + 1;
  }
}

// One placeholder: its text in the recipe and the prerequisites it adds (in $$ form, for
// secondary expansion: another study's fragment may be read after this one).
void placeholder(const std::string& study, const std::string& inner, const std::string& where, Expanded& e) {
  const std::vector<std::string> part = split(inner);
  const std::string& name = part[0];
  const auto other = [&](std::size_t k) { return part.size() > k ? part[k] : study; };
  // In the recipe as it is; as a prerequisite with every $ doubled, for secondary expansion.
  const auto both = [&](const std::string& make) {
    e.recipe += "$(" + make + ")";
    std::string doubled;
    for (const char ch : "$(" + make + ")") doubled += ch == '$' ? std::string("$$") : std::string(1, ch);
    e.prerequisites.push_back(doubled);
  };
  if ((name == "averages" || name == "extracts" || name == "fields") && part.size() <= 2) {
    // (case_files, make/runs.mk: every case's file, or with SO_FAR the finished cases'; a call,
    // not a substitution reference, whose ':' would read as a rule's in a prerequisite)
    const char* file = name == "averages" ? "avg.json" : name == "extracts" ? "extract.h5" : "field.h5";
    both(fmt::format("call case_files,{},{}", file, other(1)));
    e.studies.insert(other(1));
  } else if (name == "pending" && part.size() <= 2) {
    // (pending_scenes, make/runs.mk: the scenes of the runs still to finish, under make verdicts
    // alone; no prerequisite, as a scene is not the run's product)
    e.recipe += fmt::format("$(call pending_scenes,{})", other(1));
    e.studies.insert(other(1));
  } else if (name == "finished" && part.size() == 1) {
    both("call finished_runs," + study);
    e.studies.insert(study);
  } else if (name == "failed" && part.size() == 1) {
    e.recipe += fmt::format("$(if $(call failed_runs,{0}),--failed $(call failed_runs,{0}))", study);
  } else if (name == "fit" && (part.size() == 2 || part.size() == 3)) {
    const std::string& s = part.size() == 3 ? part[1] : study;
    const std::string& kind = part.back();
    if (kind != "hematocrit" && kind != "adhesion" && kind != "viscosity")
      fail(where + ": {fit:" + kind + "}: a study's fits are hematocrit, adhesion and viscosity");
    const std::string file = fmt::format("{}-{}.json", s, kind);
    e.studies.insert(s);
    e.recipe += "$(FITS_DIR)/" + file;
    e.prerequisites.push_back("$$(FITS_DIR)/" + file);
  } else if (name == "file" && part.size() == 2 && !part[1].empty()) {
    e.recipe += part[1];
    e.prerequisites.push_back(part[1]);
  } else if (name == "profile_file" && part.size() == 1) {
    both("PROFILE_FILE");
  } else if (part.size() == 1 && (name == "profile" || name == "fits" || name == "figures" || name == "output")) {
    e.recipe += name == "profile" ? "$(PROFILE)" : name == "fits" ? "$(FITS_DIR)" : name == "figures" ? "$(FIG_DIR)" : "$@";
  } else {
    fail(where + ": unknown placeholder {" + inner + "}");
  }
}

Expanded expand_command(const std::string& study, const Product& p, const std::string& where) {
  Expanded e;
  const std::string& c = p.command;
  const std::size_t space = c.find(' ');
  const std::string stage = c.substr(0, space);
  if (!product_stages().contains(stage))
    fail(where + ": command must start with rbc-fit, rbc-plot, rbc-validate or rbc-report, not \"" + stage + "\"");
  e.recipe = "$(BIN)/" + stage;
  for (std::size_t k = stage.size(); k < c.size(); ++k) {
    if (c[k] == '}') fail(where + ": unmatched } in the command");
    if (c[k] != '{') {
      if (c[k] == '$') e.recipe += "$$";  // a literal $ reaches the shell as one
      else e.recipe += c[k];
      continue;
    }
    const std::size_t close = c.find('}', k);
    if (close == std::string::npos) fail(where + ": unmatched { in the command");
    placeholder(study, c.substr(k + 1, close - k - 1), where, e);
    k = close;
  }
  e.prerequisites.push_back("$(BIN)/" + stage);  // new code remakes the product
  return e;
}

}  // namespace

std::string product_path(const std::string& output) {
  const bool json = output.size() > 5 && output.ends_with(".json");
  return (json ? "$(FITS_DIR)/" : "$(FIG_DIR)/") + output;
}

std::vector<Product> read_products(const std::string& study_path) {
  toml::table t;
  try {
    t = toml::parse_file(study_path);
  } catch (const toml::parse_error& e) {
    fail(study_path + ": malformed TOML: " + std::string(e.description()));
  }
  std::vector<Product> out;
  if (!t.contains("product")) return out;
  const toml::array* list = t["product"].as_array();
  if (!list || !list->is_array_of_tables()) fail(study_path + ": product must be [[product]] entries");
  std::set<std::string> outputs;
  for (const auto& node : *list) {
    const toml::table& entry = *node.as_table();
    const std::string where = study_path + " [[product]] " + std::to_string(out.size() + 1);
    Product p;
    for (auto&& [key, value] : entry) {
      const std::string k(key.str());
      if (k == "output" || k == "command" || k == "caption") {
        const auto s = value.value<std::string>();
        if (!s || s->empty()) fail(where + ": " + k + " must be a non-empty string");
        (k == "output" ? p.output : k == "command" ? p.command : p.caption) = *s;
      } else if (k == "needs" || k == "reads") {
        const toml::array* a = value.as_array();
        const std::string what = k == "needs" ? " must be an array of product outputs" : " must be an array of file paths";
        if (!a) fail(where + ": " + k + what);
        for (const auto& n : *a) {
          const auto s = n.value<std::string>();
          if (!s || s->empty() || s->find(' ') != std::string::npos) fail(where + ": " + k + what);
          (k == "needs" ? p.needs : p.reads).push_back(*s);
        }
      } else {
        fail(where + ": unknown key " + k + " (expected output, command, needs, reads, caption)");
      }
    }
    if (p.output.empty() || p.command.empty()) fail(where + ": needs output and command");
    if (p.output.find('/') != std::string::npos || p.output.find(' ') != std::string::npos)
      fail(where + ": output is a file name, without a folder or spaces");
    if (!outputs.insert(p.output).second) fail(where + ": a second product " + p.output);
    out.push_back(std::move(p));
  }
  for (const Product& p : out)
    for (const std::string& n : p.needs)
      if (!outputs.contains(n)) fail(study_path + ": product " + p.output + " needs " + n + ", which the study does not make");
  // A placeholder naming another study names one that exists (else it would read no runs).
  const std::filesystem::path dir = std::filesystem::path(study_path).parent_path();
  for (const Product& p : out)
    for (std::size_t at = p.command.find('{'); at != std::string::npos; at = p.command.find('{', at + 1)) {
      const std::vector<std::string> part = split(p.command.substr(at + 1, p.command.find('}', at) - at - 1));
      const bool names_study = ((part[0] == "averages" || part[0] == "extracts" || part[0] == "fields" || part[0] == "pending") && part.size() == 2) ||
                               (part[0] == "fit" && part.size() == 3);
      if (names_study && !std::filesystem::exists(dir / (part[1] + ".toml")))
        fail(study_path + ": product " + p.output + " reads study " + part[1] + ", but " +
             (dir / (part[1] + ".toml")).string() + " does not exist");
    }
  return out;
}

std::string product_caption(const std::string& study_path, const std::string& output) {
  for (const Product& p : read_products(study_path))
    if (p.output == output) return p.caption;
  return "";
}

std::string product_rules(const std::string& study, const std::vector<Product>& products) {
  std::string paths;
  for (const Product& p : products) paths += " " + product_path(p.output);
  // A study that declares nothing makes its runs' averages.
  if (products.empty()) paths = fmt::format(" $(addsuffix /avg.json,$({}_CASES))", study);
  std::string text = fmt::format("{}_PRODUCTS :={}\nstudy-{}: $({}_PRODUCTS)\n", study, paths, study, study);
  std::set<std::string> reads;
  for (const Product& p : products) {
    const Expanded e = expand_command(study, p, "study " + study + ", product " + p.output);
    reads.insert(e.studies.begin(), e.studies.end());
    std::string prerequisites;
    for (const std::string& q : e.prerequisites) prerequisites += " " + q;
    // (each study read: its case list, which changes when a case is added or dropped; make/runs.mk)
    for (const std::string& r : e.studies) prerequisites += " $$(RUNS)/" + r + ".cases";
    for (const std::string& n : p.needs) prerequisites += " " + product_path(n);
    for (const std::string& f : p.reads) prerequisites += " " + f;
    text += fmt::format("{}:{} | build\n\t@mkdir -p $(FIG_DIR) $(FITS_DIR)\n\t$(Q){} --overwrite\n", product_path(p.output),
                        prerequisites, e.recipe);
  }
  // The studies its products read (make verdicts makes a product only where each has a finished run).
  if (!reads.empty()) {
    text += study + "_READS :=";
    for (const std::string& r : reads) text += " " + r;
    text += "\n";
  }
  return text;
}

}  // namespace rbc::study
