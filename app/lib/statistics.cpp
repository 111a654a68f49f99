// SPDX-License-Identifier: GPL-3.0-or-later
// Sections: histograms | slope fit | maximum likelihood | broken power law | bootstrap | broken fraction | CSV.
#include "app/lib/statistics.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "app/lib/output.h"
#include "sim/random.h"

namespace fragsim {

// ---------------------------------------------------------------- histograms

std::vector<double> log_bin_edges(double low, double high, int per_decade) {
  std::vector<double> edges;
  if (!(low > 0) || !(high >= low) || !std::isfinite(high) || per_decade < 1) return edges;
  // The edges are 10^(k / per_decade); the first is the largest at or below `low`, the last the
  // smallest at or above `high`, judged on the edges as computed (log10 alone can be an ulp off).
  const auto edge = [per_decade](int k) { return std::pow(10.0, static_cast<double>(k) / per_decade); };
  int first = static_cast<int>(std::floor(std::log10(low) * per_decade));
  while (edge(first) > low) --first;
  while (edge(first + 1) <= low) ++first;
  int last = static_cast<int>(std::ceil(std::log10(high) * per_decade));
  while (edge(last) < high) ++last;
  while (last - 1 > first && edge(last - 1) >= high) --last;
  for (int k = first; k <= std::max(last, first + 1); ++k) edges.push_back(edge(k));
  return edges;
}

std::vector<HistogramBin> histogram(const std::vector<double>& masses, const std::vector<double>& edges, double total) {
  std::vector<HistogramBin> bins;
  for (size_t k = 0; k + 1 < edges.size(); ++k) bins.push_back({edges[k], edges[k + 1], 0, 0.0});
  for (double m : masses) {
    const auto it = std::upper_bound(edges.begin(), edges.end(), m);
    if (it == edges.begin()) continue;
    size_t k = static_cast<size_t>(it - edges.begin()) - 1;
    if (k >= bins.size()) {
      if (m == edges.back() && !bins.empty())
        k = bins.size() - 1;
      else
        continue;
    }
    ++bins[k].count;
  }
  for (auto& b : bins) b.density = total > 0 ? b.count / total / (b.high - b.low) : 0.0;
  return bins;
}

// ---------------------------------------------------------------- slope fit

SlopeFit fit_slope(const std::vector<HistogramBin>& bins, double low, double high) {
  SlopeFit fit;
  fit.low = low;
  fit.high = high;
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::vector<std::pair<double, double>> points;
  for (const auto& b : bins) {
    const double centre = std::sqrt(b.low * b.high);
    if (b.count == 0 || centre < low || centre > high) continue;
    const double x = std::log10(centre), y = std::log10(b.density);
    points.emplace_back(x, y);
    n += 1, sx += x, sy += y, sxx += x * x, sxy += x * y;
  }
  fit.bins = static_cast<int>(n);
  const double d = n * sxx - sx * sx;
  if (n < 3 || !(d > 0)) return fit;
  const double slope = (n * sxy - sx * sy) / d;
  const double intercept = (sy - slope * sx) / n;
  double residual = 0;
  for (const auto& [x, y] : points) residual += (y - intercept - slope * x) * (y - intercept - slope * x);
  fit.beta = -slope;
  fit.beta_err = std::sqrt(residual / (n - 2) * n / d);
  fit.valid = true;
  return fit;
}

// ---------------------------------------------------------------- maximum likelihood

namespace {

double standard_deviation(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  const double m = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  double s = 0;
  for (double e : v) s += (e - m) * (e - m);
  return std::sqrt(s / static_cast<double>(v.size() - 1));
}

struct TailFit {
  double alpha = 0, xmin = 0, ks = INFINITY;
  size_t start = 0;
  size_t candidates = 0, scanned = 0;  // distinct x_min candidates, and how many were scanned
};

// Best x_min over candidate ranks of sorted data (Clauset et al. 2009, section 3.3).
TailFit best_tail(const std::vector<double>& x, int min_tail) {
  TailFit best;
  const size_t n = x.size();
  if (n < static_cast<size_t>(min_tail) || min_tail < 2) return best;
  // ln x once; suffix sums of it for alpha-hat in O(1) per candidate.
  std::vector<double> log_x(n), suffix(n + 1, 0.0);
  for (size_t k = 0; k < n; ++k) log_x[k] = std::log(x[k]);
  for (size_t k = n; k-- > 0;) suffix[k] = suffix[k + 1] + log_x[k];
  std::vector<size_t> candidates;
  for (size_t k = 0; k + min_tail <= n; ++k)
    if (k == 0 || x[k] != x[k - 1]) candidates.push_back(k);
  // Every candidate is scanned while candidates x data stay within kXminScanBudget (all the
  // pooled sweeps here: ~5500 masses); beyond, the scan (O(n^2)) is thinned to that many
  // candidates, evenly spaced in rank, and the fit says so. A candidate's KS distance is a running
  // maximum, so its scan stops as soon as it can no longer win: once it exceeds the best distance
  // so far, or reaches it from a larger x_min (ties go to the smaller x_min, as in a full scan in
  // rank order). The argmin is therefore exactly that of a full scan, in any order of the
  // candidates; they are visited coarse-first (every kCoarseCandidates-th part of the ranks, then
  // the rest in rank order), which finds a near-best distance early so that the rest stop sooner:
  // 1.6x-3.2x fewer steps on Table 2's pooled masses, within 5 % of starting from the best
  // distance itself.
  best.candidates = candidates.size();
  const size_t most = std::max<size_t>(400, static_cast<size_t>(kXminScanBudget / static_cast<double>(n)));
  if (candidates.size() > most) {
    std::vector<size_t> thinned;
    for (size_t q = 0; q < most; ++q) thinned.push_back(candidates[q * candidates.size() / most]);
    candidates.swap(thinned);
  }
  best.scanned = candidates.size();
  constexpr size_t kCoarseCandidates = 32;
  const size_t stride = std::max<size_t>(1, candidates.size() / kCoarseCandidates);
  auto scan = [&](size_t start) {
    const double xmin = x[start];
    const double tail = static_cast<double>(n - start);
    const double log_sum = suffix[start] - tail * log_x[start];
    if (!(log_sum > 0)) return;
    const double alpha = 1 + tail / log_sum;
    const bool wins_tie = start < best.start || !std::isfinite(best.ks);
    double ks = 0, below = 0;  // below: (k - start) / tail, the last step's `above`
    for (size_t k = start; k < n && (ks < best.ks || (wins_tie && ks == best.ks)); ++k) {
      const double model = 1 - std::exp((1 - alpha) * (log_x[k] - log_x[start]));  // 1 - (x / xmin)^(1 - alpha)
      const double above = static_cast<double>(k - start + 1) / tail;
      ks = std::max(ks, std::max(std::abs(model - below), std::abs(above - model)));
      below = above;
    }
    if (ks < best.ks || (wins_tie && ks == best.ks))
      best.alpha = alpha, best.xmin = xmin, best.ks = ks, best.start = start;
  };
  for (size_t q = 0; q < candidates.size(); q += stride) scan(candidates[q]);
  for (size_t q = 0; q < candidates.size(); ++q)
    if (q % stride != 0) scan(candidates[q]);
  return best;
}

struct LikelihoodRatio {
  double lambda = 0, llr = 0, p = 1;
};

// Power law (MLE exponent) against exponential (MLE rate) on sorted data from rank `start`.
LikelihoodRatio compare_tails(const std::vector<double>& data, size_t start) {
  LikelihoodRatio r;
  const size_t n = data.size() - start;
  if (n < 2) return r;
  const double xmin = data[start];
  double excess = 0, log_sum = 0;
  for (size_t k = start; k < data.size(); ++k) excess += data[k] - xmin, log_sum += std::log(data[k] / xmin);
  if (!(excess > 0) || !(log_sum > 0)) return r;
  const double alpha = 1 + static_cast<double>(n) / log_sum;
  r.lambda = static_cast<double>(n) / excess;
  std::vector<double> l(n);
  for (size_t k = 0; k < n; ++k) {
    const double x = data[start + k];
    l[k] = (std::log((alpha - 1) / xmin) - alpha * std::log(x / xmin)) - (std::log(r.lambda) - r.lambda * (x - xmin));
  }
  r.llr = std::accumulate(l.begin(), l.end(), 0.0);
  const double mean = r.llr / static_cast<double>(n);
  double var = 0;
  for (double v : l) var += (v - mean) * (v - mean);
  var /= static_cast<double>(n);
  r.p = var > 0 ? std::erfc(std::abs(r.llr) / std::sqrt(2.0 * static_cast<double>(n) * var)) : 0.0;
  return r;
}

}  // namespace

// ---------------------------------------------------------------- broken power law

namespace {

// phi_k(z) = integral over u in [0, 1] of u^k e^(z u), k = 0, 1, 2: the segments' normalising
// integrals and their derivatives in the exponent, integral_0^H s^k e^(c s) ds = H^(k+1) phi_k(c H).
// Its series sum_j z^j / (j! (j + k + 1)) where |z| < 1 (the closed forms cancel there).
// phi0 alone (the likelihood needs no more), and all three from one exp and one expm1 (Newton's
// step); phi0 is the same number either way.
double phi0(double z) {
  if (std::abs(z) < 1) {
    double term = 1, sum = 0;  // term = z^j / j!
    for (int j = 0; j < 30; ++j) sum += term / (j + 1), term *= z / (j + 1);
    return sum;
  }
  return std::expm1(z) / z;
}
struct Phi {
  double p0, p1, p2;
};
Phi phi012(double z) {
  if (std::abs(z) < 1) {
    double term = 1, p0 = 0, p1 = 0, p2 = 0;
    for (int j = 0; j < 30; ++j) p0 += term / (j + 1), p1 += term / (j + 2), p2 += term / (j + 3), term *= z / (j + 1);
    return {p0, p1, p2};
  }
  const double e = std::exp(z);
  return {std::expm1(z) / z, (e * (z - 1) + 1) / (z * z), (e * (z * z - 2 * z + 2) - 2) / (z * z * z)};
}

// The broken power law's sufficient statistics for one break m_b: counts and sums of ln(x / m_b)
// below and above it, and the segments' lengths in ln x.
struct BreakStatistics {
  double below = 0, above = 0;            // data in [x_min, m_b), [m_b, largest]
  double log_below = 0, log_above = 0;    // their sums of ln(x / m_b) (<= 0, >= 0)
  double lower_span = 0, upper_span = 0;  // ln(m_b / x_min), ln(largest / m_b)
};

// The gradient and Hessian of ln Z in (beta_low, beta), Z = integral of (x / m_b)^-beta(x)
// d(x / m_b) (ln Z itself: break_log_likelihood).
struct Normaliser {
  double d1, d2, d11, d22, d12;
};
// The arguments of phi for the lower segment (in s = -ln(x / m_b)) and the upper one.
struct SegmentArguments {
  double zl, zu;
};
SegmentArguments segment_arguments(const BreakStatistics& s, double beta_low, double beta) {
  return {-(1 - beta_low) * s.lower_span, (1 - beta) * s.upper_span};
}
Normaliser normaliser(const BreakStatistics& s, double beta_low, double beta) {
  const double lo = s.lower_span, hi = s.upper_span;
  const auto [zl, zu] = segment_arguments(s, beta_low, beta);
  const Phi l = phi012(zl), u = phi012(zu);
  const double z = lo * l.p0 + hi * u.p0;
  const double z1 = lo * lo * l.p1, z2 = -hi * hi * u.p1;
  const double z11 = lo * lo * lo * l.p2, z22 = hi * hi * hi * u.p2;
  return {z1 / z, z2 / z, z11 / z - (z1 / z) * (z1 / z), z22 / z - (z2 / z) * (z2 / z), -(z1 / z) * (z2 / z)};
}

// The log-likelihood less the constant -n ln m_b.
double break_log_likelihood(const BreakStatistics& s, double beta_low, double beta) {
  const auto [zl, zu] = segment_arguments(s, beta_low, beta);
  const double log_z = std::log(s.lower_span * phi0(zl) + s.upper_span * phi0(zu));
  return -(s.below + s.above) * log_z - beta_low * s.log_below - beta * s.log_above;
}

// Both exponents at their maximum likelihood for one break: Newton's method, halving a step that
// does not raise the likelihood (it is concave: ln Z is a log-sum-exp of a linear function of
// them). Exponents are kept within +-kExponentBound (beyond, e^(z) overflows nowhere: |z| < 400).
constexpr double kExponentBound = 20;
struct BreakExponents {
  double beta_low, beta, log_likelihood;
  bool converged;
};
BreakExponents break_exponents(const BreakStatistics& s, double start) {
  const double n = s.below + s.above;
  double a = start, b = start, ll = break_log_likelihood(s, a, b);
  for (int iteration = 0; iteration < 100; ++iteration) {
    const Normaliser z = normaliser(s, a, b);
    const double g1 = -n * z.d1 - s.log_below, g2 = -n * z.d2 - s.log_above;
    const double h11 = -n * z.d11, h22 = -n * z.d22, h12 = -n * z.d12;
    const double det = h11 * h22 - h12 * h12;
    if (!(det > 0) || !(h11 < 0)) break;  // not negative definite: the data leave an exponent free
    const double da = -(h22 * g1 - h12 * g2) / det, db = -(h11 * g2 - h12 * g1) / det;
    double step = 1;
    for (; step > 1e-6; step *= 0.5) {
      const double na = std::clamp(a + step * da, -kExponentBound, kExponentBound);
      const double nb = std::clamp(b + step * db, -kExponentBound, kExponentBound);
      const double nll = break_log_likelihood(s, na, nb);
      if (nll >= ll) {
        a = na, b = nb, ll = nll;
        break;
      }
    }
    if (step <= 1e-6 || std::max(std::abs(da), std::abs(db)) * step < 1e-10)
      return {a, b, ll, std::abs(a) < kExponentBound && std::abs(b) < kExponentBound};
  }
  return {a, b, ll, false};
}

// The fit on sorted, positive, finite data.
BrokenPowerLawFit broken_fit_sorted(const std::vector<double>& x, double xmin, int min_segment,
                                    double min_upper_decades) {
  BrokenPowerLawFit fit;
  fit.xmin = xmin;
  const size_t first = static_cast<size_t>(std::lower_bound(x.begin(), x.end(), xmin) - x.begin());
  const size_t n = x.size();
  if (min_segment < 2 || !(xmin > 0) || n < first + 2 * static_cast<size_t>(min_segment)) return fit;
  const double largest = x.back();
  // Prefix sums of ln x over the tail, for each break's statistics in O(1).
  std::vector<double> prefix(n + 1, 0.0);
  for (size_t k = first; k < n; ++k) prefix[k + 1] = prefix[k] + std::log(x[k]);
  const double tail_log_sum = prefix[n] - prefix[first];
  const double single = 1 + static_cast<double>(n - first) / (tail_log_sum - (n - first) * std::log(xmin));
  double best = -INFINITY;
  double highest_candidate = 0;  // g, the largest break the window allows
  for (size_t j = first + min_segment; j + min_segment <= n; ++j) {
    if (x[j] == x[j - 1]) continue;  // a break at the first of equal data: they lie above it
    const double mb = x[j];
    if (!(mb > xmin) || std::log10(largest / mb) < min_upper_decades) continue;
    highest_candidate = mb;
    const double log_mb = std::log(mb);
    BreakStatistics s;
    s.below = static_cast<double>(j - first), s.above = static_cast<double>(n - j);
    s.log_below = (prefix[j] - prefix[first]) - s.below * log_mb;
    s.log_above = (prefix[n] - prefix[j]) - s.above * log_mb;
    s.lower_span = std::log(mb / xmin), s.upper_span = std::log(largest / mb);
    ++fit.candidates;
    const BreakExponents e = break_exponents(s, std::isfinite(single) ? single : 2.0);
    const double ll = e.log_likelihood - (s.below + s.above) * log_mb;
    if (!e.converged || !(ll > best)) continue;
    best = ll;
    fit.valid = true;
    fit.beta_low = e.beta_low, fit.beta = e.beta, fit.log_likelihood = ll;
    fit.break_mass = mb, fit.largest = largest;
    fit.below = static_cast<int>(j - first), fit.above = static_cast<int>(n - j);
  }
  fit.break_at_limit = fit.valid && fit.break_mass == highest_candidate;
  return fit;
}

std::vector<double> positive_sorted(std::vector<double> data) {
  data.erase(std::remove_if(data.begin(), data.end(), [](double v) { return !(v > 0) || !std::isfinite(v); }),
             data.end());
  std::sort(data.begin(), data.end());
  return data;
}

}  // namespace

BrokenPowerLawFit fit_broken_power_law(std::vector<double> data, double xmin, int min_segment,
                                       double min_upper_decades) {
  return broken_fit_sorted(positive_sorted(std::move(data)), xmin, min_segment, min_upper_decades);
}

// ---------------------------------------------------------------- bootstrap

double half_range68(std::vector<double> v) {
  if (v.size() < 2) return 0;
  std::sort(v.begin(), v.end());
  const auto quantile = [&](double q) {
    const double at = q * static_cast<double>(v.size() - 1);
    const size_t k = std::min(v.size() - 2, static_cast<size_t>(at));
    return v[k] + (at - static_cast<double>(k)) * (v[k + 1] - v[k]);
  };
  return 0.5 * (quantile(0.84134) - quantile(0.15866));
}

namespace {

// The exponents of the resamples that could be fitted: beta_mle, and beta_large of those whose
// broken power law could be fitted too.
struct BootstrapExponents {
  std::vector<double> mle, large;
};

// `bootstrap` resamples, each drawn by draw(resample), sorted and fitted whole (x_min, then the
// break); resamples that cannot be fitted are skipped.
template <typename Draw>
BootstrapExponents bootstrap_exponents(int bootstrap, int min_tail, Draw draw) {
  BootstrapExponents out;
  std::vector<double> resample;
  for (int b = 0; b < bootstrap; ++b) {
    draw(resample);
    std::sort(resample.begin(), resample.end());
    const TailFit r = best_tail(resample, min_tail);
    if (!std::isfinite(r.ks)) continue;
    out.mle.push_back(r.alpha);
    const BrokenPowerLawFit large = broken_fit_sorted(resample, r.xmin, kMinSegment, kMinUpperDecades);
    if (large.valid) out.large.push_back(large.beta);
  }
  return out;
}

}  // namespace

TailFits fit_tails(std::vector<double> data, int min_tail, int bootstrap, uint64_t seed) {
  TailFits fits;
  PowerLawFit& fit = fits.mle;
  data = positive_sorted(std::move(data));
  const TailFit t = best_tail(data, min_tail);
  if (!std::isfinite(t.ks)) return fits;
  fit.valid = true;
  fit.beta = t.alpha;
  fit.xmin = t.xmin;
  fit.ks = t.ks;
  fit.tail = static_cast<int>(data.size() - t.start);
  fit.candidates = static_cast<int>(t.candidates);
  fit.scanned = static_cast<int>(t.scanned);

  // Exponential of the same tail, and Vuong's likelihood ratio test (Clauset et al. section 5);
  // also over the whole range (x_min = smallest datum), which is where the paper's eye compares.
  const LikelihoodRatio tail = compare_tails(data, t.start);
  fit.exp_lambda = tail.lambda;
  fit.llr = tail.llr;
  fit.llr_p = tail.p;
  const LikelihoodRatio full = compare_tails(data, 0);
  fit.llr_full = full.llr;
  fit.llr_full_p = full.p;

  fits.large = broken_fit_sorted(data, t.xmin, kMinSegment, kMinUpperDecades);

  // Bootstrap: resample the whole data set, redo the whole fit (x_min included).
  Random rng(seed);
  const BootstrapExponents estimates = bootstrap_exponents(bootstrap, min_tail, [&](std::vector<double>& resample) {
    resample.resize(data.size());
    for (double& v : resample) v = data[static_cast<size_t>(rng.uniform() * static_cast<double>(data.size()))];
  });
  fit.bootstrap = static_cast<int>(estimates.mle.size());
  fit.beta_half68 = half_range68(estimates.mle);
  fit.beta_err = standard_deviation(estimates.mle);
  if (fits.large.valid) {
    fits.large.bootstrap = static_cast<int>(estimates.large.size());
    fits.large.beta_err = standard_deviation(estimates.large);
    fits.large.beta_half68 = half_range68(estimates.large);
  }
  return fits;
}

PowerLawFit fit_power_law(std::vector<double> data, int min_tail, int bootstrap, uint64_t seed) {
  return fit_tails(std::move(data), min_tail, bootstrap, seed).mle;
}

GroupBootstrap group_bootstrap(const std::vector<std::vector<double>>& groups, int min_tail, int bootstrap,
                               uint64_t seed) {
  GroupBootstrap out;
  if (groups.empty()) return out;
  std::vector<std::vector<double>> clean(groups.size());
  for (size_t g = 0; g < groups.size(); ++g)
    for (double v : groups[g])
      if (v > 0 && std::isfinite(v)) clean[g].push_back(v);
  Random rng(seed);
  const BootstrapExponents estimates = bootstrap_exponents(bootstrap, min_tail, [&](std::vector<double>& pooled) {
    pooled.clear();
    for (size_t k = 0; k < clean.size(); ++k) {
      const auto& g = clean[static_cast<size_t>(rng.uniform() * static_cast<double>(clean.size()))];
      pooled.insert(pooled.end(), g.begin(), g.end());
    }
  });
  out.resamples = static_cast<int>(estimates.mle.size());
  out.beta_err = standard_deviation(estimates.mle);
  out.beta_half68 = half_range68(estimates.mle);
  out.large_resamples = static_cast<int>(estimates.large.size());
  out.beta_large_err = standard_deviation(estimates.large);
  out.beta_large_half68 = half_range68(estimates.large);
  return out;
}

// ---------------------------------------------------------------- broken fraction

std::vector<BrokenFractionBin> broken_fraction(const std::vector<double>& s_over_l, const std::vector<uint8_t>& broken,
                                               int bins) {
  std::vector<BrokenFractionBin> out;
  if (s_over_l.empty() || bins < 1) return out;
  const double high = *std::max_element(s_over_l.begin(), s_over_l.end());
  const double width = high / bins;
  for (int k = 0; k < bins; ++k) out.push_back({k * width, (k + 1) * width, 0, 0, 0.0, 0.0});
  for (size_t b = 0; b < s_over_l.size(); ++b) {
    const int k = std::min(bins - 1, static_cast<int>(s_over_l[b] / width));
    ++out[k].beams;
    if (broken[b]) ++out[k].broken;
  }
  // The paper's p(s/l) = b N_broken(s/l) / N(s/l) (its Eq. "fraction"), b such that the integral
  // over the bins that hold beams is p0 = N_broken / N (docs/model.md#broken-fraction). A bin without beams
  // has no fraction (NaN, an empty CSV cell).
  int broken_total = 0;
  double fraction_integral = 0;
  for (auto& bin : out) {
    broken_total += bin.broken;
    bin.fraction = bin.beams ? static_cast<double>(bin.broken) / bin.beams : NAN;
    if (bin.beams) fraction_integral += bin.fraction * width;
  }
  const double p0 = static_cast<double>(broken_total) / static_cast<double>(s_over_l.size());
  const double b = fraction_integral > 0 ? p0 / fraction_integral : 0.0;
  for (auto& bin : out) {
    bin.p = bin.beams ? b * bin.fraction : NAN;
    const double f = (bin.broken + 0.5) / (bin.beams + 1.0);
    bin.p_err = bin.beams ? b * std::sqrt(f * (1 - f) / bin.beams) : NAN;
  }
  return out;
}

BrokenFractionTrend broken_fraction_trend(const std::vector<BrokenFractionBin>& bins, int min_beams) {
  BrokenFractionTrend t;
  double all_beams = 0;
  for (const auto& b : bins) all_beams += b.beams;
  const BrokenFractionBin *low = nullptr, *first = nullptr;
  for (const auto& b : bins) {
    if (b.beams < min_beams) continue;
    if (!first) first = &b;
    ++t.bins;
    t.last_s_over_l = 0.5 * (b.low + b.high);
    if (!t.rises && low) {
      const double err = std::hypot(b.p_err, low->p_err);
      if (b.p - low->p > 2 * err) {
        t.rises = true;
        t.low_s_over_l = 0.5 * (low->low + low->high), t.low_p = low->p, t.low_err = low->p_err;
        t.low_is_first = low == first;
        t.rise_s_over_l = 0.5 * (b.low + b.high), t.rise_p = b.p, t.rise_err = b.p_err;
        t.sigmas = (b.p - low->p) / err;
        double after = 0;
        for (const auto& c : bins)
          if (c.low > low->low) after += c.beams;
        t.beams_after_low = all_beams > 0 ? after / all_beams : 0;
      }
    }
    if (!low || b.p < low->p) low = &b;
  }
  return t;
}

// ---------------------------------------------------------------- CSV

namespace {

// histogram.csv: one row per logarithmic mass bin, all fragments and those of 2+ polygons.
struct HistogramRow {
  HistogramBin all, multi;
};

void histogram_columns(CsvRow& r, const HistogramRow& row) {
  const HistogramBin& a = row.all;
  r("mass_low_g", a.low)("mass_high_g", a.high)("mass_centre_g", std::sqrt(a.low * a.high))("count_all", a.count)(
      "F_all_per_g", a.density)("count_multi", row.multi.count)("F_multi_per_g", row.multi.density);
}

// broken_fraction.csv: one row per s/l bin; undefined fractions are empty cells.
void broken_fraction_columns(CsvRow& r, const BrokenFractionBin& b) {
  r("s_over_l_low", b.low)("s_over_l_high", b.high)("s_over_l_centre", 0.5 * (b.low + b.high))("beams", b.beams)(
      "broken", b.broken)("fraction_broken", finite_or_none(b.fraction))("p", finite_or_none(b.p))(
      "p_err", finite_or_none(b.p_err));
}

}  // namespace

std::string histogram_csv(const std::vector<HistogramBin>& all, const std::vector<HistogramBin>& multi) {
  std::vector<HistogramRow> rows;
  for (size_t k = 0; k < all.size(); ++k) rows.push_back({all[k], k < multi.size() ? multi[k] : HistogramBin{}});
  return csv_text(rows, histogram_columns);
}

std::string broken_fraction_csv(const std::vector<BrokenFractionBin>& bins) {
  return csv_text(bins, broken_fraction_columns);
}

}  // namespace fragsim

namespace fragsim {

FragmentAnalysis analyse_fragments(const std::vector<double>& masses, const std::vector<int>& polygons, int bootstrap) {
  FragmentAnalysis a;
  a.fragments = static_cast<int>(masses.size());
  std::vector<double> multi;
  for (size_t k = 0; k < masses.size(); ++k) {
    a.total_mass += masses[k];
    a.largest_mass = std::max(a.largest_mass, masses[k]);
    if (polygons[k] == 1)
      ++a.singles;
    else
      multi.push_back(masses[k]);
  }
  if (masses.empty()) return a;
  const double smallest = *std::min_element(masses.begin(), masses.end());
  const std::vector<double> edges = log_bin_edges(smallest, a.largest_mass, kHistogramBinsPerDecade);
  a.histogram_all = histogram(masses, edges, static_cast<double>(masses.size()));
  // F(m) of the fragments of 2+ polygons is normalised by all fragments, singles included
  // (docs/model.md#statistics: singles are left out of the fits, not out of the count).
  a.histogram_multi = histogram(multi, edges, static_cast<double>(masses.size()));
  const TailFits fits = fit_tails(multi, 10, bootstrap);
  a.mle = fits.mle;
  a.large = fits.large;
  if (a.mle.valid) {
    const double largest_multi = *std::max_element(multi.begin(), multi.end());
    a.slope = fit_slope(a.histogram_multi, a.mle.xmin, largest_multi);
    a.tail_decades = std::log10(largest_multi / a.mle.xmin);
  }
  return a;
}

}  // namespace fragsim
