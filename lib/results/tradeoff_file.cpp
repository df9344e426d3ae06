#include "results/tradeoff_file.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "io/json_file.hpp"
#include "io/remake_hint.hpp"
#include "results/average_file.hpp"
#include "results/json_reader.hpp"

namespace rbc::results {

std::string knob_text(const KnobValue& v) {
  return std::holds_alternative<std::string>(v) ? std::get<std::string>(v) : fmt::format("{:.3g}", std::get<double>(v));
}

namespace {

json knob_json(const KnobValue& v) {
  return std::holds_alternative<std::string>(v) ? json(std::get<std::string>(v)) : json(std::get<double>(v));
}

KnobValue knob_of(const json& v, const std::string& where) {
  if (v.is_string()) return v.get<std::string>();
  if (v.is_number()) return v.get<double>();
  throw std::invalid_argument(where + " is neither a number nor a name");
}

json case_json(const TradeoffCase& c) {
  return {{"capillary", c.capillary}, {"viscosity_contrast", c.viscosity_contrast},
          {"adhesion_energy", c.adhesion_energy}, {"hematocrit", c.hematocrit}};
}

TradeoffCase case_of(const Reader& r) {
  return {r.number("capillary"), r.number("viscosity_contrast"), r.number("adhesion_energy"), r.number("hematocrit")};
}

json optional_json(const std::optional<Estimate>& e) { return e ? to_json(*e) : json(nullptr); }

json spread_json(const std::optional<ReplicaSpread>& s) {
  if (!s) return nullptr;
  return {{"mean", s->mean}, {"relative_sd", s->relative_sd}, {"relative_stderr", s->relative_stderr}};
}

json summary_json(const std::optional<PairedSummary>& s) {
  if (!s) return nullptr;
  return {{"mean", s->mean}, {"pair_stderr", s->pair_stderr},
          {"sd", s->sd ? json(*s->sd) : json(nullptr)}, {"stderr", s->stderr_ ? json(*s->stderr_) : json(nullptr)}};
}

std::optional<ReplicaSpread> spread_of(const Reader& r, const char* key) {
  if (!r.has(key)) return std::nullopt;
  const Reader s = r.at(key);
  return ReplicaSpread{s.number("mean"), s.number("relative_sd"), s.number("relative_stderr")};
}

std::optional<PairedSummary> summary_of(const Reader& r, const char* key) {
  if (!r.has(key)) return std::nullopt;
  const Reader s = r.at(key);
  return PairedSummary{s.number("mean"), s.number("pair_stderr"), s.optional_number("sd"), s.optional_number("stderr")};
}

const json& array_at(const json& j, const char* key, const std::string& origin) {
  if (!j.contains(key) || !j[key].is_array()) throw std::invalid_argument(fmt::format("{}: fit file lacks \"{}\"", origin, key));
  return j[key];
}

}  // namespace

json to_json(const Tradeoff& t) {
  json groups = json::array(), replicas = json::array(), paired = json::array();
  for (const KnobSeries& g : t.groups) {
    json runs = json::array();
    for (const TradeoffRun& r : g.runs)
      runs.push_back({{"value", knob_json(r.value)},
                      {"flux_ratio", optional_json(r.flux_ratio)},
                      {"normalized_viscosity", optional_json(r.normalized_viscosity)},
                      {"flux_ratio_change", optional_json(r.flux_ratio_change)},
                      {"viscosity_change", optional_json(r.viscosity_change)},
                      {"concentration_difference", r.concentration_difference ? json(*r.concentration_difference) : json(nullptr)},
                      {"cpu_seconds_per_strain", r.cpu_seconds_per_strain},
                      {"quality", to_json(r.quality)},
                      {"strain", r.strain}});
    json centre = json::object();
    for (const auto& [k, v] : g.centre) centre[k] = knob_json(v);
    groups.push_back({{"case", case_json(g.case_)}, {"knob", g.knob}, {"centre", centre}, {"finest", knob_json(g.finest)}, {"runs", runs}});
  }
  for (const ReplicaGroup& r : t.replicas)
    replicas.push_back({{"case", case_json(r.case_)},
                        {"knob", r.knob ? json(*r.knob) : json(nullptr)},
                        {"value", r.value ? knob_json(*r.value) : json(nullptr)},
                        {"seeds", r.seeds},
                        {"flux_ratio", spread_json(r.flux_ratio)},
                        {"normalized_viscosity", spread_json(r.normalized_viscosity)}});
  for (const PairedChange& p : t.paired)
    paired.push_back({{"knob", p.knob},
                      {"value", knob_json(p.value)},
                      {"finest", knob_json(p.finest)},
                      {"pairs", p.pairs},
                      {"cases", p.cases},
                      {"flux_ratio_change", summary_json(p.flux_ratio_change)},
                      {"viscosity_change", summary_json(p.viscosity_change)}});
  return {{"schema", tradeoff_schema}, {"fit", "tradeoff"}, {"model", t.model},
          {"groups", groups}, {"replicas", replicas}, {"paired", paired}};
}

Tradeoff tradeoff_from_json(const json& j, const std::string& origin) {
  if (!j.is_object() || j.value("fit", "") != "tradeoff")
    throw std::invalid_argument(origin + ": not an rbc-fit output of kind tradeoff");
  const Reader r(j, origin, "fit file");
  r.require_schema(tradeoff_schema, "rbc-fit");
  Tradeoff t;
  t.model = r.has("model") ? r.text("model") : "";
  const json& groups = array_at(j, "groups", origin);
  for (std::size_t i = 0; i < groups.size(); ++i) {
    const std::string at = fmt::format("groups.{}.", i);
    const Reader g(groups[i], origin, "fit file", at);
    KnobSeries s;
    s.case_ = case_of(g.at("case"));
    s.knob = g.text("knob");
    s.finest = knob_of(groups[i].value("finest", json()), origin + ": " + at + "finest");
    if (groups[i].contains("centre") && groups[i]["centre"].is_object())
      for (const auto& [k, v] : groups[i]["centre"].items()) s.centre[k] = knob_of(v, origin + ": " + at + "centre." + k);
    const json& runs = array_at(groups[i], "runs", origin + ": " + at);
    for (std::size_t k = 0; k < runs.size(); ++k) {
      const Reader x(runs[k], origin, "fit file", at + fmt::format("runs.{}.", k));
      const Reader q = x.at("quality");
      s.runs.push_back({knob_of(runs[k].value("value", json()), origin + ": " + at + "value"),
                        x.optional_estimate("flux_ratio"), x.optional_estimate("normalized_viscosity"),
                        x.optional_estimate("flux_ratio_change"), x.optional_estimate("viscosity_change"),
                        x.optional_number("concentration_difference"), x.number("cpu_seconds_per_strain"),
                        Quality{q.number("area_drift"), q.number("perimeter_drift"), q.number("max_mach"),
                                q.number("mass_drift"), q.integer("flux_error_blocks"), q.boolean("flux_error_trusted")},
                        x.number("strain")});
    }
    t.groups.push_back(std::move(s));
  }
  if (j.contains("replicas")) {
    const json& replicas = array_at(j, "replicas", origin);
    for (std::size_t i = 0; i < replicas.size(); ++i) {
      const std::string at = fmt::format("replicas.{}.", i);
      const Reader g(replicas[i], origin, "fit file", at);
      ReplicaGroup rg;
      rg.case_ = case_of(g.at("case"));
      if (g.has("knob")) rg.knob = g.text("knob");
      if (g.has("value")) rg.value = knob_of(replicas[i]["value"], origin + ": " + at + "value");
      rg.seeds = static_cast<std::size_t>(g.integer("seeds"));
      rg.flux_ratio = spread_of(g, "flux_ratio");
      rg.normalized_viscosity = spread_of(g, "normalized_viscosity");
      t.replicas.push_back(std::move(rg));
    }
  }
  if (j.contains("paired")) {
    const json& paired = array_at(j, "paired", origin);
    for (std::size_t i = 0; i < paired.size(); ++i) {
      const std::string at = fmt::format("paired.{}.", i);
      const Reader p(paired[i], origin, "fit file", at);
      t.paired.push_back({p.text("knob"), knob_of(paired[i].value("value", json()), origin + ": " + at + "value"),
                          knob_of(paired[i].value("finest", json()), origin + ": " + at + "finest"),
                          static_cast<std::size_t>(p.integer("pairs")), static_cast<std::size_t>(p.integer("cases")),
                          summary_of(p, "flux_ratio_change"), summary_of(p, "viscosity_change")});
    }
  }
  return t;
}

Tradeoff read_tradeoff(const std::string& path) {
  return io::with_remake_hint(path, [&] { return tradeoff_from_json(io::read_json_file(path), path); });
}

}  // namespace rbc::results
