#include "claims/criteria.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <toml++/toml.h>

namespace rbc::claims {
namespace {

// Every key of the file, by section: where it goes in Criteria. A key's value must be a
// positive finite number unless its entry says an integer or a list.
struct Key {
  double Criteria::*number = nullptr;
  int Criteria::*integer = nullptr;
  std::vector<double> Criteria::*list = nullptr;
};

const std::map<std::string, std::map<std::string, Key>>& keys() {
  static const std::map<std::string, std::map<std::string, Key>> k{
      {"judge",
       {{"min_steady_strain", {&Criteria::min_steady_strain}},
        {"max_perimeter_drift", {&Criteria::max_perimeter_drift}},
        {"max_area_drift", {&Criteria::max_area_drift}}}},
      {"claim2", {{"capillary", {&Criteria::claim2_capillary}}}},
      {"claim4",
       {{"smallest_max_flux", {&Criteria::smallest_max_flux}},
        {"smallest_max_tolerance", {&Criteria::smallest_max_tolerance}},
        {"capillary", {&Criteria::gain_capillary}},
        {"adhesion", {&Criteria::gain_adhesion}},
        {"gain_introduction", {&Criteria::gain_introduction}},
        {"gain_results", {&Criteria::gain_results}},
        {"best_adhesive_max_flux", {&Criteria::best_adhesive_max_flux}},
        {"gain_tolerance", {&Criteria::gain_tolerance}}}},
      {"claim5",
       {{"wide_share", {&Criteria::wide_share}},
        {"viscosity_gap", {&Criteria::viscosity_gap}},
        {"gap_tolerance", {&Criteria::gap_tolerance}}}},
      {"dense", {{"hematocrit", {&Criteria::dense_hematocrit}}}},
      {"claim7", {{"merge_tolerance", {&Criteria::merge_tolerance}}}},
      {"claim9",
       {{"smoothing_half_width", {&Criteria::smoothing_half_width}},
        {"peaks", {nullptr, &Criteria::profile_peaks}},
        {"central_half_width", {&Criteria::central_half_width}}}},
      {"reversibility",
       {{"fraction", {&Criteria::reversible_fraction}},
        {"fraction_low", {&Criteria::fraction_low}},
        {"fraction_high", {&Criteria::fraction_high}},
        {"rate", {&Criteria::reversible_rate}},
        {"rate_low", {&Criteria::rate_low}},
        {"rate_high", {&Criteria::rate_high}},
        {"physiological_adhesion", {&Criteria::physiological_adhesion}},
        {"seed_reversible", {nullptr, nullptr, &Criteria::seed_reversible}},
        {"seed_irreversible", {nullptr, nullptr, &Criteria::seed_irreversible}},
        {"seed_hematocrit", {&Criteria::seed_reversibility_hematocrit}},
        {"seed_capillary", {&Criteria::seed_reversibility_capillary}}}},
  };
  return k;
}

[[noreturn]] void fail(const std::string& origin, const std::string& what) {
  throw std::invalid_argument(origin + ": " + what);
}

bool positive(const toml::node& n) {
  const std::optional<double> v = n.value<double>();
  return v && std::isfinite(*v) && *v > 0;
}

}  // namespace

Criteria parse_criteria(const std::string& text, const std::string& origin) {
  toml::table file;
  try {
    file = toml::parse(text, origin);
  } catch (const toml::parse_error& e) {
    fail(origin, std::string(e.description()));
  }
  for (auto&& [section, node] : file) {
    const std::string s(section.str());
    if (!keys().contains(s)) fail(origin, "unknown section [" + s + "]");
    if (!node.is_table()) fail(origin, "[" + s + "] must be a table");
    for (auto&& [key, value] : *node.as_table())
      if (!keys().at(s).contains(std::string(key.str()))) fail(origin, "unknown key " + s + "." + std::string(key.str()));
  }
  Criteria c;
  for (const auto& [s, entries] : keys())
    for (const auto& [name, key] : entries) {
      const std::string where = s + "." + name;
      const toml::node* n = file[s][name].node();
      if (!n) fail(origin, "lacks " + where);
      if (key.number) {
        if (!positive(*n)) fail(origin, where + " must be a positive number");
        c.*key.number = *n->value<double>();
      } else if (key.integer) {
        if (!n->is_integer() || *n->value<std::int64_t>() < 1) fail(origin, where + " must be a positive integer");
        c.*key.integer = static_cast<int>(*n->value<std::int64_t>());
      } else {
        const toml::array* a = n->as_array();
        if (!a || a->empty()) fail(origin, where + " must be a list of positive numbers");
        for (const toml::node& x : *a) {
          if (!positive(x)) fail(origin, where + " must be a list of positive numbers");
          (c.*key.list).push_back(*x.value<double>());
        }
      }
    }
  if (!(c.fraction_low <= c.reversible_fraction && c.reversible_fraction <= c.fraction_high))
    fail(origin, "reversibility.fraction must lie in [fraction_low, fraction_high]");
  if (!(c.rate_low <= c.reversible_rate && c.reversible_rate <= c.rate_high))
    fail(origin, "reversibility.rate must lie in [rate_low, rate_high]");
  return c;
}

Criteria read_criteria(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_criteria(text.str(), path);
}

}  // namespace rbc::claims
