// Claim 9: the peaks of the dense suspension's concentration profile.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "claims/checks.hpp"
#include "claims/criteria.hpp"
#include "claims/select.hpp"

namespace rbc::claims {
namespace {


// A run's profile smoothed by a running mean over |y_i - y_j| <= h (h in units of W, so the
// count does not change with R0), then folded about the centre line: rows j and n-1-j averaged
// (the profile stays full width, now symmetric).
std::vector<double> folded(const Criteria& c, const std::vector<double>& y, const std::vector<double>& v) {
  const std::size_t n = y.size();
  std::vector<double> s(n, 0.0);
  for (std::size_t j = 0; j < n; ++j) {
    int k = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (std::abs(y[i] - y[j]) <= c.smoothing_half_width + 1e-12) s[j] += v[i], ++k;
    s[j] /= k;
  }
  std::vector<double> f(n);
  for (std::size_t j = 0; j < n; ++j) f[j] = (s[j] + s[n - 1 - j]) / 2;
  return f;
}

struct Profile {
  std::vector<double> y;       ///< y/W of the rows
  std::vector<Measured> rows;  ///< folded (symmetric about the centre line)
  Measured central;            ///< the share of cells within central_half_width of the centre
  std::size_t runs = 0;
};

double central_share(const Criteria& c, const std::vector<double>& y, const std::vector<double>& phi) {
  double centre = 0, all = 0;
  for (std::size_t j = 0; j < y.size(); ++j) {
    all += phi[j];
    if (std::abs(y[j] - 0.5) < c.central_half_width) centre += phi[j];
  }
  return all > 0 ? centre / all : NAN;
}

// The runs' folded profiles, averaged over the seeds with their spread as the error (one run:
// its own block errors, taken as known).
Profile profile_of(const Criteria& c, const std::vector<const results::Average*>& runs) {
  Profile p;
  p.runs = runs.size();
  if (runs.empty()) return p;
  std::vector<std::vector<double>> f;
  std::vector<double> shares;
  for (const results::Average* r : runs) {
    const std::vector<double>&y = r->concentration_profile.y, &phi = r->concentration_profile.value;
    f.push_back(folded(c, y, phi));
    shares.push_back(central_share(c, y, phi));
  }
  const double n = static_cast<double>(runs.size());
  const auto pooled = [&](const std::vector<double>& x, double own_err) {
    double mean = 0, var = 0;
    for (const double v : x) mean += v / n;
    if (x.size() < 2) return Measured{mean, own_err};
    for (const double v : x) var += (v - mean) * (v - mean) / (n - 1);
    return Measured{mean, std::sqrt(var / n), n - 1};
  };
  const std::size_t rows = f.front().size();
  std::vector<double> own(rows, 0.0);
  if (runs.size() == 1) {
    const results::Profile& cp = runs.front()->concentration_profile;
    own = folded(c, cp.y, cp.stderr_);  // smoothing errors as if correlated: no reduction
  }
  for (std::size_t k = 0; k < rows; ++k) {
    std::vector<double> x;
    for (const auto& run : f) x.push_back(run[k]);
    p.rows.push_back(pooled(x, own[k]));
  }
  p.y = runs.front()->concentration_profile.y;
  p.central = pooled(shares, 0.0);
  return p;
}

struct Peaks {
  int all = 0, significant = 0;
  std::string where;
};

// The folded profile's local maxima, then, one at a time, the least prominent maximum that does
// not rise significantly above the higher of its two flanking troughs (the lowest points
// between it and its neighbouring maxima) is merged into its neighbour, until every maximum
// left is significant: a peak split by an insignificant dip (at the centre line, say) counts
// once, a ripple not at all.
Peaks peaks_of(const Profile& p) {
  const std::vector<Measured>& m = p.rows;
  const std::size_t n = m.size();
  std::vector<std::size_t> maxima;
  for (std::size_t k = 1; k + 1 < n; ++k)
    if (m[k].mean > m[k - 1].mean && m[k].mean >= m[k + 1].mean) maxima.push_back(k);
  Peaks out;
  out.all = static_cast<int>(maxima.size());
  const auto lowest = [&](std::size_t a, std::size_t b) {
    std::size_t t = a;
    for (std::size_t i = a; i <= b; ++i)
      if (m[i].mean < m[t].mean) t = i;
    return t;
  };
  for (;;) {
    std::size_t weakest = maxima.size();
    double least = INFINITY;
    for (std::size_t q = 0; q < maxima.size(); ++q) {
      const std::size_t k = maxima[q];
      const std::size_t left = lowest(q == 0 ? 0 : maxima[q - 1], k);
      const std::size_t right = lowest(k, q + 1 < maxima.size() ? maxima[q + 1] : n - 1);
      const std::size_t key = m[left].mean > m[right].mean ? left : right;
      if (compare(m[k], m[key]) <= 0 && m[k].mean - m[key].mean < least) {
        least = m[k].mean - m[key].mean;
        weakest = q;
      }
    }
    if (weakest == maxima.size()) break;
    maxima.erase(maxima.begin() + static_cast<std::ptrdiff_t>(weakest));
  }
  out.significant = static_cast<int>(maxima.size());
  for (const std::size_t k : maxima) out.where += fmt::format("{}{:.2f}", out.where.empty() ? "at y/W = " : ", ", p.y[k]);
  if (out.where.empty()) out.where = "none";
  return out;
}

}  // namespace

Verdict concentration_peaks(const Judged& j) {
  const Criteria& c = j.runs.criteria;
  const std::string s = fmt::format("At Ca = 25, phi = {}, eps_bar = 0 the concentration profile has {} peaks; at large eps_bar the peaks go and cells gather at the centre",
                                    c.dense_hematocrit, c.profile_peaks);
  std::map<double, std::vector<const results::Average*>> by_eps;
  for (const results::Average& a : j.runs.dense_runs)
    if (contrast(a) == 1.0 && !a.concentration_profile.y.empty()) by_eps[adhesion(a)].push_back(&a);
  if (!by_eps.count(0.0) || by_eps.size() < 2) return missing(9, s, "concentration-dense averages at eps_bar = 0 and above");
  const double large = by_eps.rbegin()->first;
  const Profile p0 = profile_of(c, by_eps.at(0.0)), p1 = profile_of(c, by_eps.at(large));
  const Peaks k0 = peaks_of(p0), k1 = peaks_of(p1);
  Verdict v{9, s,
            fmt::format("eps_bar = 0: {} local maxima, {} significant peaks ({}; {} runs); eps_bar = {}: {} local maxima, {} significant peaks ({}); share of cells within {} W of the centre {} -> {}",
                        k0.all, k0.significant, k0.where, p0.runs, large, k1.all, k1.significant, k1.where, c.central_half_width,
                        show(p0.central), show(p1.central)),
            fmt::format("the profile smoothed over +-{} W and folded about the centre line; a peak counts when it rises significantly (at {:.0f} % over the seeds) "
                        "above the higher of its flanking troughs, insignificant ones merged into their neighbours: "
                        "reproduced if eps_bar = 0 shows exactly {} significant peaks and the largest eps_bar fewer than {} significant ones with a significantly larger central share; "
                        "not reproduced if eps_bar = 0 shows more than {} significant peaks or fewer than {} local maxima at all, or the largest eps_bar keeps {} significant peaks or a significantly smaller central share",
                        c.smoothing_half_width, 100 * confidence, c.profile_peaks, c.profile_peaks, c.profile_peaks, c.profile_peaks,
                        c.profile_peaks),
            Outcome::not_resolved, {}, {}, {}};
  // A larger energy still to come is the claim's "large eps_bar": the end judged is not it yet,
  // and only eps_bar = 0's own peaks can refute.
  std::vector<const results::Average*> larger = points_to_come(j.runs.dense_runs, j.runs.dense_pending);
  std::erase_if(larger, [&](const results::Average* p) { return contrast(*p) != 1.0 || adhesion(*p) <= large; });
  v.measured += to_come_text(larger);
  const int centre = compare(p1.central, p0.central);
  const bool zero_refutes = k0.significant > c.profile_peaks || k0.all < c.profile_peaks;
  if (k0.significant == c.profile_peaks && k1.significant < c.profile_peaks && centre > 0 && larger.empty())
    v.outcome = Outcome::reproduced;
  else if (zero_refutes || (larger.empty() && (k1.significant >= c.profile_peaks || centre < 0)))
    v.outcome = Outcome::not_reproduced;
  else if (!larger.empty())
    v.would_change = fmt::format("the runs at the larger eps_bar still to come ({})", adhesion(*larger.front()));
  else
    v.would_change = "more seeds at eps_bar = 0 and the largest eps_bar (their peaks' and central shares' intervals)";
  return v;
}

}  // namespace rbc::claims
