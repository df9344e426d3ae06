// The seeds a verdict asks (claims.hpp, Verdict::asks), and their union over the claims.
#include <map>
#include <stdexcept>

#include "claims/checks.hpp"
#include "results/average_file.hpp"

namespace rbc::claims {

void ask(Verdict& v, const results::FitGroup& group, double x, int seeds) {
  // Only a hematocrit group's key is a point's case (its x the achieved phi); an adhesion or
  // viscosity group's spans eps_bar.
  if (group.key.spans_adhesion || group.key.hematocrit) throw std::logic_error("seeds asked of a group that is not a hematocrit group");
  if (seeds > 0) v.asks.push_back({group.key.case_, x, seeds, v.claim});
}

void ask(Verdict& v, const results::FitGroup& group, int seeds) {
  for (const results::FitPoint& p : group.data) ask(v, group, p.x, seeds);
}

void ask(Verdict& v, const results::Average& point, int seeds) {
  results::Case c = point.case_;
  c.seed = 0;
  if (seeds > 0) v.asks.push_back({c, point.hematocrit, seeds, v.claim});
}

std::vector<results::SeedAsk> seed_asks(const std::vector<Verdict>& verdicts) {
  std::vector<results::SeedAsk> out;
  std::map<std::string, std::size_t> at;  // point -> its index in out
  for (const Verdict& v : verdicts)
    for (const results::SeedAsk& a : v.asks) {
      nlohmann::json key = results::to_json(a.point);
      key["@hematocrit"] = a.hematocrit;
      const auto [it, fresh] = at.try_emplace(key.dump(), out.size());
      if (fresh) out.push_back(a);
      else if (a.seeds > out[it->second].seeds) out[it->second] = a;
    }
  return out;
}

}  // namespace rbc::claims
