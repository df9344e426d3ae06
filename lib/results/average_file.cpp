#include "results/average_file.hpp"

#include <fmt/format.h>

#include <fstream>
#include <stdexcept>

#include "io/json_file.hpp"
#include "io/output_file.hpp"
#include "io/remake_hint.hpp"
#include "results/json_reader.hpp"

namespace rbc::results {
namespace {

using nlohmann::json;

Profile profile_of(const Reader& r, const char* value) {
  Profile p{r.numbers("y"), r.numbers(value), r.numbers("stderr")};
  if (p.value.size() != p.y.size() || p.stderr_.size() != p.y.size())
    throw std::invalid_argument("profile arrays of different lengths");
  return p;
}

json profile_json(const Profile& p, const char* value) {
  return {{"y", p.y}, {value, p.value}, {"stderr", p.stderr_}};
}

json to_json(const Cost& c);
json to_json(const Dynamics& d);

template <class T>
json optional_json(const std::optional<T>& v) {
  return v ? to_json(*v) : json(nullptr);
}
json optional_json(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }

}  // namespace

json to_json(const Estimate& e) {
  json j{{"mean", e.mean}, {"stderr", e.stderr_}};
  if (e.replica_sd) j["replica_sd"] = *e.replica_sd;
  return j;
}

json to_json(const Case& c) {
  return {{"capillary", c.capillary},   {"viscosity_contrast", c.viscosity_contrast},
          {"adhesion_energy", c.adhesion_energy}, {"reynolds", c.reynolds},
          {"radius_lattice", c.radius_lattice},   {"width", c.width},
          {"length", c.length},         {"collision", c.collision},
          {"kernel", c.kernel},         {"tau_out", c.tau_out},
          {"seed", c.seed},             {"strain", c.strain}};
}

json to_json(const Quality& q) {
  return {{"area_drift", q.area_drift}, {"perimeter_drift", q.perimeter_drift},
          {"max_mach", q.max_mach},     {"mass_drift", q.mass_drift},
          {"flux_error_blocks", q.flux_error_blocks},
          {"flux_error_trusted", q.flux_error_trusted}};
}

namespace {
json to_json(const Cost& c) {
  json j{{"wall_seconds", c.wall_seconds}, {"cpu_seconds", c.cpu_seconds}, {"threads", c.threads},
         {"lattice_updates", c.lattice_updates}};
  if (!c.populations.empty()) j["populations"] = c.populations;
  return j;
}
json to_json(const Dynamics& d) {
  return {{"inclination", to_json(d.inclination)}, {"angle_rate", d.angle_rate},
          {"membrane_rate", d.membrane_rate}, {"lateral_position", to_json(d.lateral_position)}};
}
}  // namespace

json to_json(const Average& a) {
  json j;
  j["schema"] = average_schema;
  j["case"] = to_json(a.case_);
  if (!a.seeds.empty()) {
    j["case"].erase("seed");
    j["seeds"] = a.seeds;
  }
  j["hematocrit"] = a.hematocrit;
  j["cells"] = a.cells;
  j["flow"] = a.flow;
  j["steady_from"] = a.steady_from;
  j["samples"] = a.samples;
  j["strain"] = a.strain;
  j["cost"] = optional_json(a.cost);
  j["flux_ratio"] = optional_json(a.flux_ratio);
  j["cell_velocity"] = optional_json(a.cell_velocity);
  j["flux_ratio_crossings"] = optional_json(a.flux_ratio_crossings);
  j["relative_viscosity"] = optional_json(a.relative_viscosity);
  j["normalized_viscosity"] = optional_json(a.normalized_viscosity);
  j["suspension_flux"] = optional_json(a.suspension_flux);
  j["cell_free_flux"] = optional_json(a.cell_free_flux);
  j["dynamics"] = optional_json(a.dynamics);
  j["concentration_profile"] = profile_json(a.concentration_profile, "phi");
  j["velocity_profile"] = profile_json(a.velocity_profile, "u");
  j["velocity_profile"]["scale"] = "u_x / u_m";
  const Aggregation& g = a.aggregation;
  j["aggregation"] = {{"clusters", optional_json(g.clusters)},
                      {"mean_cluster_size", optional_json(g.mean_cluster_size)},
                      {"aggregated_fraction", optional_json(g.aggregated_fraction)},
                      {"breakups_per_strain", optional_json(g.breakups_per_strain)},
                      {"threshold_sigma", g.threshold_sigma}};
  if (g.halves)
    j["aggregation"]["halves"] = {{"from_strain", g.halves->from_strain},
                                  {"mean_cluster_size", g.halves->mean_cluster_size},
                                  {"breakups_per_strain", g.halves->breakups_per_strain}};
  j["quality"] = to_json(a.quality);
  if (a.provenance.results_version > 0)
    j["provenance"] = {{"results_version", a.provenance.results_version},
                       {"simulated_by", a.provenance.simulated_by},
                       {"averaged_by", a.provenance.averaged_by},
                       {"scene_digest", a.provenance.scene_digest}};
  return j;
}

Average average_from_json(const json& j, const std::string& origin) {
  if (!j.is_object()) throw std::invalid_argument(origin + ": not an avg.json (not a JSON object)");
  const Reader r(j, origin, "avg.json");
  r.require_schema(average_schema, "rbc-average");
  Average a;
  a.strain = r.number("strain");
  const Reader c = r.at("case");
  a.case_ = read_case(c, 1, a.strain);
  if (j.contains("seeds")) {
    for (const double s : r.numbers("seeds")) a.seeds.push_back(static_cast<long>(s));
    a.case_.seed = 0;
  }
  a.hematocrit = r.number("hematocrit");
  a.cells = r.integer("cells");
  a.flow = r.has("flow") ? r.text("flow") : "channel";
  a.steady_from = r.number("steady_from");
  a.samples = r.has("samples") ? r.integer("samples") : 0;
  if (r.has("cost")) {
    const Reader k = r.at("cost");
    a.cost = Cost{k.number("wall_seconds"), k.number("cpu_seconds"), k.number("threads"),
                  k.number("lattice_updates"), k.has("populations") ? k.text("populations") : ""};
  }
  r.at("flux_ratio");  // present in every avg.json (null in shear)
  a.flux_ratio = r.optional_estimate("flux_ratio");
  r.at("cell_velocity");
  a.cell_velocity = r.optional_estimate("cell_velocity");
  a.flux_ratio_crossings = r.optional_estimate("flux_ratio_crossings");
  r.at("relative_viscosity");
  a.relative_viscosity = r.optional_estimate("relative_viscosity");
  r.at("normalized_viscosity");
  a.normalized_viscosity = r.optional_estimate("normalized_viscosity");
  a.suspension_flux = r.optional_estimate("suspension_flux");
  a.cell_free_flux = r.optional_number("cell_free_flux");
  if (r.has("dynamics")) {
    const Reader d = r.at("dynamics");
    a.dynamics = Dynamics{d.required_estimate("inclination"), d.number("angle_rate"),
                          d.number("membrane_rate"), d.required_estimate("lateral_position")};
  }
  const auto profile = [&](const char* key, const char* value) {
    try {
      return profile_of(r.at(key), value);
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      if (what.starts_with(origin)) throw;
      throw std::invalid_argument(fmt::format("{}: avg.json {}: {}", origin, key, what));
    }
  };
  a.concentration_profile = profile("concentration_profile", "phi");
  a.velocity_profile = profile("velocity_profile", "u");
  const Reader g = r.at("aggregation");
  a.aggregation.clusters = g.optional_estimate("clusters");
  a.aggregation.mean_cluster_size = g.optional_estimate("mean_cluster_size");
  a.aggregation.aggregated_fraction = g.optional_estimate("aggregated_fraction");
  a.aggregation.breakups_per_strain = g.optional_number("breakups_per_strain");
  a.aggregation.threshold_sigma = g.has("threshold_sigma") ? g.number("threshold_sigma") : 0;
  if (g.has("halves")) {
    const Reader h = g.at("halves");
    const auto two = [&](const char* key) {
      const std::vector<double> v = h.numbers(key);
      if (v.size() != 2) throw std::invalid_argument(origin + ": avg.json aggregation.halves." + key + " is not two numbers");
      return std::array<double, 2>{v[0], v[1]};
    };
    a.aggregation.halves = Halves{two("from_strain"), two("mean_cluster_size"), two("breakups_per_strain")};
  }
  const Reader q = r.at("quality");
  a.quality = {q.number("area_drift"), q.number("perimeter_drift"), q.number("max_mach"),
               q.number("mass_drift"), q.integer("flux_error_blocks"), q.boolean("flux_error_trusted")};
  if (r.has("provenance")) {
    const Reader p = r.at("provenance");
    a.provenance = {static_cast<int>(p.integer("results_version")), p.text("simulated_by"),
                    p.text("averaged_by"), p.text("scene_digest")};
  }
  return a;
}

double parameter(const Average& a, const std::string& name) {
  const Case& c = a.case_;
  if (name == "hematocrit") return a.hematocrit;
  if (name == "capillary") return c.capillary;
  if (name == "viscosity_contrast") return c.viscosity_contrast;
  if (name == "adhesion_energy") return c.adhesion_energy;
  if (name == "reynolds") return c.reynolds;
  if (name == "radius_lattice") return c.radius_lattice;
  if (name == "tau_out") return c.tau_out;
  if (name == "strain") return c.strain;
  if (name == "width") return static_cast<double>(c.width);
  if (name == "length") return static_cast<double>(c.length);
  throw std::invalid_argument("no numeric case parameter \"" + name + "\" in avg.json");
}

const std::optional<Estimate>& estimate_named(const Average& a, const std::string& name) {
  if (name == "flux_ratio") return a.flux_ratio;
  if (name == "cell_velocity") return a.cell_velocity;
  if (name == "relative_viscosity") return a.relative_viscosity;
  if (name == "normalized_viscosity") return a.normalized_viscosity;
  if (name == "flux_ratio_crossings") return a.flux_ratio_crossings;
  if (name == "suspension_flux") return a.suspension_flux;
  throw std::invalid_argument("no estimate \"" + name + "\" in avg.json");
}

Average read_average(const std::string& path) {
  return io::with_remake_hint(path, [&] { return average_from_json(io::read_json_file(path), path); });
}

std::vector<Average> read_averages(const std::vector<std::string>& paths) {
  std::vector<Average> all;
  for (const auto& path : paths) all.push_back(read_average(path));
  return all;
}

void write_average(const Average& a, const std::string& path, bool overwrite) {
  io::OutputFile output(path, overwrite);
  std::ofstream(output.partial()) << to_json(a).dump(1) << "\n";
  output.commit();
}

}  // namespace rbc::results
