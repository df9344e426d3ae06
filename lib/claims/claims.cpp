#include "claims/claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "claims/checks.hpp"
#include "claims/criteria.hpp"
#include "claims/select.hpp"
#include "results/pool.hpp"

namespace rbc::claims {

std::string Verdict::verdict() const {
  switch (outcome) {
    case Outcome::reproduced: return "reproduced";
    case Outcome::not_reproduced: return "not reproduced";
    case Outcome::no_verdict: return "no verdict";
    case Outcome::not_resolved: break;
  }
  return qualifier.empty() ? "not resolved" : "not resolved " + qualifier;
}

Verdict missing(int claim, const std::string& seed_says, const std::string& what) {
  Verdict v{claim, seed_says, "no data: " + what, "", Outcome::not_resolved, {}, {}, {}};
  v.would_change = "the runs: " + what;
  return v;
}

bool within_bias(double relative_effect, const analysis::BiasRange& bias) {
  return bias.measured() && std::abs(relative_effect) <= bias.width();
}

std::string bias_text(const char* quantity, const analysis::BiasRange& bias) {
  return fmt::format("the effect is within the {:.0f} % that the resolution bias of {} ({:+.0f} ... {:+.0f} %) can make between two cases",
                     100 * bias.width(), quantity, 100 * bias.lo, 100 * bias.hi);
}

namespace {

// A point of one finished seed with more to come is held back, still to come: one run's block
// error would pass for the seeds' spread, several times larger (the fits leave its group out
// alike, fit/optima.hpp). A point of two finished seeds or more is judged while the rest run.
void hold_back_lone_seeds(std::vector<results::Average>& finished, const std::vector<results::Average>& pending) {
  std::map<std::string, int> seeds;
  for (const results::Average& a : finished) ++seeds[results::point_key(a)];
  std::set<std::string> held;
  for (const results::Average& a : pending)
    if (const auto it = seeds.find(results::point_key(a)); it != seeds.end() && it->second == 1) held.insert(it->first);
  std::erase_if(finished, [&](const results::Average& a) { return held.contains(results::point_key(a)); });
}

}  // namespace

std::vector<Verdict> check_claims(const Evidence& given) {
  Evidence runs = given;
  hold_back_lone_seeds(runs.flux_runs, runs.flux_pending);
  hold_back_lone_seeds(runs.lambda10_runs, runs.lambda10_pending);
  hold_back_lone_seeds(runs.dense_runs, runs.dense_pending);
  hold_back_lone_seeds(runs.capillary_runs, runs.capillary_pending);
  Judged j{runs, runs};
  const Criteria& c = runs.criteria;
  for (std::vector<results::Average>* r : {&j.pooled.flux_runs, &j.pooled.lambda10_runs, &j.pooled.dense_runs, &j.pooled.capillary_runs})
    *r = results::pool_replicas(*r);
  std::vector<Verdict> v = {optimal_hematocrit_exists(j),
                            optimal_hematocrit_moves(j),
                            optimal_adhesion_exists(j),
                            adhesion_lifts_flux(j),
                            adhesion_lowers_then_raises_viscosity(j),
                            dense_viscosity_minimum(j),
                            shear_thinning(j),
                            lambda_ten_aggregates_persist(j),
                            concentration_peaks(j),
                            reversible_aggregation(j)};
  // No verdict rests on a transient: each claim's runs need a steady part of their own.
  const std::vector<results::Average>* sets[] = {&runs.flux_runs, &runs.flux_runs, &runs.flux_runs, &runs.flux_runs, &runs.flux_runs,
                                               &runs.flux_runs, &runs.capillary_runs, &runs.lambda10_runs, &runs.dense_runs, &runs.dense_runs};
  for (std::size_t k = 0; k < v.size(); ++k) {
    // A membrane stretched past its shape targets biases what the run measures: say how many
    // runs a verdict rests on that did, and how far the worst went.
    std::size_t past = 0;
    results::Quality worst;
    for (const results::Average& a : *sets[k]) {
      worst.perimeter_drift = std::max(worst.perimeter_drift, a.quality.perimeter_drift);
      worst.area_drift = std::max(worst.area_drift, a.quality.area_drift);
      if (a.quality.perimeter_drift > c.max_perimeter_drift || a.quality.area_drift > c.max_area_drift) ++past;
    }
    if (past > 0)
      v[k].measured += fmt::format("; {} of {} runs past the membrane's shape targets ({:.3g} % in perimeter, {:.3g} % in area; "
                                   "the largest {:.3g} % and {:.3g} %)",
                                   past, sets[k]->size(), 100 * c.max_perimeter_drift, 100 * c.max_area_drift,
                                   100 * worst.perimeter_drift, 100 * worst.area_drift);
    const double shortest = shortest_span(*sets[k]);
    if (std::isfinite(shortest) && shortest < c.min_steady_strain) {
      v[k].outcome = Outcome::no_verdict;
      v[k].qualifier.clear();
      v[k].would_change = fmt::format("runs with at least {} steady strain units (the shortest has {:.3g})", c.min_steady_strain, shortest);
    }
    // Seeds are asked only where seeds are what is missing: not of a verdict reached, nor of one
    // the resolution bias or too short runs hold open.
    if (v[k].outcome != Outcome::not_resolved || !v[k].qualifier.empty()) v[k].asks.clear();
  }
  return v;
}

std::string markdown(const std::vector<Verdict>& verdicts, const std::string& profile, const analysis::ResolutionBias& bias,
                     const Criteria& c, const std::string& title) {
  std::string md = fmt::format("# {}\n\n", title.empty() ? fmt::format("The seed's claims at profile `{}`", profile) : title);
  std::string unjudged;
  for (const Verdict& v : verdicts)
    if (v.outcome == Outcome::no_verdict) unjudged += fmt::format("{}{}", unjudged.empty() ? "" : ", ", v.claim);
  if (!unjudged.empty())
    md += fmt::format("**No verdicts** for claims {}: their runs are shorter than {} steady strain units, a transient that measures nothing. "
                      "The table shows what the runs gave.\n\n",
                      unjudged, c.min_steady_strain);
  md += fmt::format("Intervals are two-sided at {:.0f} %, Student's t over the placement seeds (N - 1 degrees of freedom; "
                    "a fitted optimum has the Welch-Satterthwaite count over its points' shares, at most the fit's residual dof where "
                    "its misfit widens the error); \"significant\" means outside them. ",
                    100 * confidence);
  md += bias.flux_ratio.measured() || bias.viscosity.measured()
            ? fmt::format("Resolution bias of this profile ({}): Qc/Q0 {:+.3g} ... {:+.3g} %, [eta] {:+.3g} ... {:+.3g} %; "
                          "no verdict rests on an effect it could make.\n\n",
                          bias.measured_by, 100 * bias.flux_ratio.lo, 100 * bias.flux_ratio.hi, 100 * bias.viscosity.lo, 100 * bias.viscosity.hi)
            : "This profile's resolution bias is not measured; the verdicts do not allow for it.\n\n";
  md += "| # | the seed says | we measure | criterion | verdict | what would change it |\n|---|---|---|---|---|---|\n";
  for (const Verdict& v : verdicts)
    md += fmt::format("| {} | {} | {} | {} | **{}** | {} |\n", v.claim, v.seed_says, v.measured, v.criterion, v.verdict(),
                      v.would_change.empty() ? "-" : v.would_change);
  return md;
}

}  // namespace rbc::claims
