#include "study/top_up.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <stdexcept>

#include "analysis/replicas.hpp"
#include "results/average_file.hpp"

namespace rbc::study {

int seeds_needed(int n, double error, double target, int max_seeds) {
  if (n < 1 || !(target > 0) || !(error >= 0)) throw std::invalid_argument("seeds_needed: bad arguments");
  if (n >= max_seeds || error <= target) return n;
  const double needed = std::ceil(n * (error / target) * (error / target) - 1e-9);
  return needed >= max_seeds ? max_seeds : std::max(n, static_cast<int>(needed));
}

std::vector<TopUp> top_up(const Study& study, const std::filesystem::path& runs, ExtraSeeds& extra,
                          const std::vector<results::SeedAsk>& asks) {
  std::vector<TopUp> added;
  if (!study.replicated || study.replicas.max_seeds <= study.replicas.seeds) return added;
  // Each point's cases in expansion order; a point is judged once all of them have finished.
  std::map<std::string, std::vector<const Case*>> points;
  std::vector<std::string> order;
  for (const Case& c : study.cases) {
    if (!points.contains(c.point)) order.push_back(c.point);
    points[c.point].push_back(&c);
  }
  for (const std::string& point : order) {
    std::vector<double> means, errors;
    std::vector<results::Average> seeds;
    for (const Case* c : points[point]) {
      const std::filesystem::path file = runs / c->name / "avg.json";
      if (!std::filesystem::exists(file)) break;
      seeds.push_back(results::read_average(file.string()));
      if (!seeds.back().flux_ratio) throw std::invalid_argument(file.string() + ": no flux_ratio estimate");
      means.push_back(seeds.back().flux_ratio->mean);
      errors.push_back(seeds.back().flux_ratio->stderr_);
    }
    if (seeds.size() < points[point].size() || means.size() < 2) continue;
    const analysis::Pooled p = analysis::pool_estimate(means, errors);
    const double relative = p.error / std::abs(p.mean);
    const int n = static_cast<int>(means.size());
    TopUp t{point, n, seeds_needed(n, relative, study.replicas.target_error, study.replicas.max_seeds), relative};
    TopUp beyond{point, n, 0, relative, 0, false};  // the largest ask above max_seeds, said once
    for (const results::SeedAsk& a : asks) {
      if (!results::asks_of(a, seeds.front())) continue;
      TopUp& to = a.seeds > study.replicas.max_seeds ? beyond : t;
      if (a.seeds > std::max(to.to, n)) to.to = a.seeds, to.claim = a.claim;
    }
    if (beyond.to > 0) added.push_back(beyond);
    if (t.to <= n || (extra.contains(point) && extra[point] >= t.to)) continue;
    extra[point] = t.to;
    added.push_back(t);
  }
  return added;
}

ExtraSeeds parse_extra_seeds(const std::string& text, const std::string& origin) {
  const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("seeds") || !j["seeds"].is_object())
    throw std::invalid_argument(origin + ": not a seeds file ({\"seeds\": {\"<point>\": n}})");
  ExtraSeeds out;
  for (const auto& [point, n] : j["seeds"].items()) {
    if (!n.is_number_integer() || n.get<int>() < 1)
      throw std::invalid_argument(origin + ": seeds of " + point + " must be a positive integer");
    out[point] = n.get<int>();
  }
  return out;
}

std::string extra_seeds_text(const ExtraSeeds& extra) {
  nlohmann::json seeds = nlohmann::json::object();
  for (const auto& [point, n] : extra) seeds[point] = n;
  return nlohmann::json{{"seeds", seeds}}.dump(2) + "\n";
}

}  // namespace rbc::study
