#include "results/pool.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>

#include "analysis/replicas.hpp"
#include "results/average_file.hpp"

namespace rbc::results {
namespace {

using Runs = std::vector<const Average*>;

// An estimate measured in every run pools; one missing anywhere is missing in the point.
std::optional<Estimate> pooled(const Runs& runs, const std::function<std::optional<Estimate>(const Average&)>& field) {
  std::vector<double> m, e;
  for (const Average* r : runs) {
    const std::optional<Estimate> x = field(*r);
    if (!x) return std::nullopt;
    m.push_back(x->mean);
    e.push_back(x->stderr_);
  }
  const analysis::Pooled p = analysis::pool_estimate(m, e);
  return Estimate{p.mean, p.error, p.spread};
}

double mean_of(const Runs& runs, const std::function<double(const Average&)>& field) {
  double sum = 0;
  for (const Average* r : runs) sum += field(*r);
  const double mean = sum / static_cast<double>(runs.size());
  // Equal values stay exactly as they are.
  return std::all_of(runs.begin(), runs.end(), [&](const Average* r) { return field(*r) == field(*runs.front()); })
             ? field(*runs.front())
             : mean;
}

std::optional<double> optional_mean(const Runs& runs, const std::function<std::optional<double>(const Average&)>& field) {
  for (const Average* r : runs)
    if (!field(*r)) return std::nullopt;
  return mean_of(runs, [&](const Average& a) { return *field(a); });
}

// Point by point; the runs of one point share the lattice, so the profiles are alike.
Profile pooled_profile(const Runs& runs, const std::function<const Profile&(const Average&)>& field) {
  Profile out = field(*runs.front());
  const std::size_t size = out.y.size();
  for (const Average* r : runs)
    if (field(*r).value.size() != size || field(*r).stderr_.size() != size)
      throw std::invalid_argument("replicas of one point with profiles of different lengths");
  for (std::size_t i = 0; i < size; ++i) {
    std::vector<double> m, e;
    for (const Average* r : runs) {
      m.push_back(field(*r).value[i]);
      e.push_back(field(*r).stderr_[i]);
    }
    const analysis::Pooled p = analysis::pool_estimate(m, e);
    out.value[i] = p.mean;
    out.stderr_[i] = p.error;
  }
  return out;
}

Average pool(const Runs& runs) {
  const Average& first = *runs.front();
  Average p = first;
  p.steady_from = mean_of(runs, [](const Average& a) { return a.steady_from; });
  p.strain = mean_of(runs, [](const Average& a) { return a.strain; });
  p.samples = static_cast<long>(mean_of(runs, [](const Average& a) { return static_cast<double>(a.samples); }));
  if (std::all_of(runs.begin(), runs.end(), [](const Average* r) { return r->cost.has_value(); })) {
    Cost c = *first.cost;
    c.wall_seconds = c.cpu_seconds = c.lattice_updates = 0;
    for (const Average* r : runs) {
      c.wall_seconds += r->cost->wall_seconds;
      c.cpu_seconds += r->cost->cpu_seconds;
      c.lattice_updates += r->cost->lattice_updates;
    }
    c.threads = mean_of(runs, [](const Average& a) { return a.cost->threads; });
    p.cost = c;
  } else {
    p.cost.reset();
  }
  p.flux_ratio = pooled(runs, [](const Average& a) { return a.flux_ratio; });
  p.cell_velocity = pooled(runs, [](const Average& a) { return a.cell_velocity; });
  p.flux_ratio_crossings = pooled(runs, [](const Average& a) { return a.flux_ratio_crossings; });
  p.relative_viscosity = pooled(runs, [](const Average& a) { return a.relative_viscosity; });
  p.normalized_viscosity = pooled(runs, [](const Average& a) { return a.normalized_viscosity; });
  p.suspension_flux = pooled(runs, [](const Average& a) { return a.suspension_flux; });
  p.cell_free_flux = optional_mean(runs, [](const Average& a) { return a.cell_free_flux; });
  if (std::all_of(runs.begin(), runs.end(), [](const Average* r) { return r->dynamics.has_value(); })) {
    p.dynamics = Dynamics{*pooled(runs, [](const Average& a) { return a.dynamics->inclination; }),
                          mean_of(runs, [](const Average& a) { return a.dynamics->angle_rate; }),
                          mean_of(runs, [](const Average& a) { return a.dynamics->membrane_rate; }),
                          *pooled(runs, [](const Average& a) { return a.dynamics->lateral_position; })};
  } else {
    p.dynamics.reset();
  }
  p.concentration_profile = pooled_profile(runs, [](const Average& a) -> const Profile& { return a.concentration_profile; });
  p.velocity_profile = pooled_profile(runs, [](const Average& a) -> const Profile& { return a.velocity_profile; });
  Aggregation& g = p.aggregation;
  g.clusters = pooled(runs, [](const Average& a) { return a.aggregation.clusters; });
  g.mean_cluster_size = pooled(runs, [](const Average& a) { return a.aggregation.mean_cluster_size; });
  g.aggregated_fraction = pooled(runs, [](const Average& a) { return a.aggregation.aggregated_fraction; });
  g.breakups_per_strain = optional_mean(runs, [](const Average& a) { return a.aggregation.breakups_per_strain; });
  // The halves are the first run's: a plateau is a property of one trajectory, not a mean.
  Quality& q = p.quality;
  for (const Average* r : runs) {
    q.area_drift = std::max(q.area_drift, r->quality.area_drift);
    q.perimeter_drift = std::max(q.perimeter_drift, r->quality.perimeter_drift);
    q.max_mach = std::max(q.max_mach, r->quality.max_mach);
    q.mass_drift = std::max(q.mass_drift, r->quality.mass_drift);
    q.flux_error_blocks = std::min(q.flux_error_blocks, r->quality.flux_error_blocks);
    q.flux_error_trusted = q.flux_error_trusted && r->quality.flux_error_trusted;
  }
  return p;
}

}  // namespace

std::string point_key(const Average& a) {
  nlohmann::json point = to_json(a.case_);
  point.erase("seed");
  // The cell count fixes the achieved hematocrit; both.
  point["@hematocrit"] = a.hematocrit;
  point["@cells"] = a.cells;
  return point.dump();
}

std::vector<Average> pool_replicas(const std::vector<Average>& runs) {
  std::vector<std::string> order;
  std::map<std::string, Runs> points;
  for (const Average& a : runs) {
    const std::string key = point_key(a);
    if (!points.contains(key)) order.push_back(key);
    points[key].push_back(&a);
  }
  std::vector<Average> out;
  for (const std::string& key : order) {
    const Runs& replicas = points[key];
    std::vector<long> seeds;
    for (const Average* r : replicas) {
      if (std::find(seeds.begin(), seeds.end(), r->case_.seed) != seeds.end())
        throw std::invalid_argument(fmt::format(
            "two averages of one point with the same placement seed {} (the same run given twice?): {}",
            r->case_.seed, to_json(r->case_).dump()));
      seeds.push_back(r->case_.seed);
    }
    Average p = replicas.size() == 1 ? *replicas.front() : pool(replicas);
    p.case_.seed = 0;
    p.seeds = seeds;
    out.push_back(std::move(p));
  }
  return out;
}

double error_dof(const Average& a) {
  return a.seeds.size() >= 2 ? static_cast<double>(a.seeds.size() - 1) : std::numeric_limits<double>::infinity();
}

}  // namespace rbc::results
