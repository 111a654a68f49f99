// SPDX-License-Identifier: GPL-3.0-or-later
// Fragment statistics (docs/model.md#statistics): the mass histogram F(m) on logarithmic bins, the
// paper's slope fit, the maximum-likelihood power-law exponent with x_min chosen by the
// Kolmogorov-Smirnov distance and a bootstrap uncertainty (Clauset, Shalizi & Newman 2009,
// SIAM Review 51, 661), an exponential fit of the same tail and the log-likelihood ratio
// between the two (Vuong's test), the large-fragment exponent beta_large (the upper segment of a
// broken power law fitted above that x_min), and the broken-beam fraction p(s/l).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace fragsim {

struct HistogramBin {
  double low = 0, high = 0;  // mass bin edges (g)
  int count = 0;             // fragments in the bin
  double density = 0;        // F(m) = count / total fragments / (high - low), 1/g
};

// Edges of logarithmic bins, `per_decade` to a decade, anchored at powers of ten (so runs and
// seeds share bins), covering [low, high].
std::vector<double> log_bin_edges(double low, double high, int per_decade);
// F(m) on the given edges; `total` is the normalising number of fragments.
std::vector<HistogramBin> histogram(const std::vector<double>& masses, const std::vector<double>& edges, double total);

struct SlopeFit {
  bool valid = false;
  double beta = 0;           // -slope of log F against log m
  double beta_err = 0;       // standard error of the slope
  double low = 0, high = 0;  // mass range fitted (g)
  int bins = 0;
};
// Least squares of log10 F against log10 m over the non-empty bins with centres in [low, high].
SlopeFit fit_slope(const std::vector<HistogramBin>& bins, double low, double high);

struct PowerLawFit {
  bool valid = false;
  double beta = 0;         // alpha-hat = 1 + n / sum ln(x_i / x_min)
  double beta_err = 0;     // bootstrap standard deviation (whole procedure, x_min included)
  double xmin = 0;         // g, chosen by the KS distance
  double ks = 0;           // KS distance at x_min
  int tail = 0;            // n: data >= x_min
  int bootstrap = 0;       // resamples used
  double beta_half68 = 0;  // half the 16 - 84 % range of the resamples' exponents (beta_err if they are normal)
  int candidates = 0;      // distinct x_min candidates (data values leaving at least min_tail points)
  int scanned = 0;         // of them scanned: all unless candidates x data > kXminScanBudget
  double exp_lambda = 0;   // 1/g, exponential fit of the tail: lambda = 1/mean(x - x_min)
  double llr = 0;          // sum over the tail of ln p_powerlaw - ln p_exponential (> 0: power law)
  double llr_p = 0;        // Vuong's two-sided p-value of the sign of llr
  double llr_full = 0;     // the same comparison over all the data (x_min = smallest datum)
  double llr_full_p = 0;
};

// The x_min scan's work limit, in candidates times data points: 5500 power-law masses (a pooled
// 32-seed point) scan all their candidates, 0.03 s a fit here; 20,000 scan 10,000 of theirs,
// 0.17 s; 10^5 scan 2000, 0.27 s.
inline constexpr double kXminScanBudget = 2e8;

// Continuous power law on data (masses). Candidate x_min values are the distinct data values
// leaving at least `min_tail` points. `bootstrap` resamples with a fixed seed (deterministic).
PowerLawFit fit_power_law(std::vector<double> data, int min_tail = 10, int bootstrap = 200, uint64_t seed = 1);

// The large-fragment exponent (docs/model.md#beta-large): a continuous broken power law fitted by
// maximum likelihood to the data in [x_min, largest],
//   p(x) = C (x / m_b)^-beta_low  for x_min <= x < m_b,   C (x / m_b)^-beta  for m_b <= x <= largest,
// truncated at the largest datum (the maximum-likelihood upper end), continuous at the break m_b.
// For each candidate break (a distinct datum leaving at least kMinSegment data on each side and
// at least kMinUpperDecades decades of mass above it) both exponents are fitted by Newton's method
// (the log-likelihood is concave in them); the break with the largest likelihood wins (ties: the
// smaller). beta, the upper exponent, is beta_large; [m_b, largest] its range. The rule and both
// constants were fixed before the fit was run on any simulation (docs/model.md#beta-large).
inline constexpr int kMinSegment = 10;           // data in each segment (the x_min scan's min_tail)
inline constexpr double kMinUpperDecades = 1.0;  // log10(largest / m_b) at least: an exponent over a decade
struct BrokenPowerLawFit {
  bool valid = false;
  double beta = 0;           // exponent above the break: beta_large
  double beta_low = 0;       // exponent below it
  double beta_err = 0;       // bootstrap standard deviation of beta (0 without a bootstrap)
  double beta_half68 = 0;    // half the 16 - 84 % range of the resamples' beta
  int bootstrap = 0;         // resamples fitted
  double xmin = 0;           // g, the lower end of the lower segment
  double break_mass = 0;     // g, m_b: the lower end of the large-fragment range
  double largest = 0;        // g, the upper end (the largest datum)
  int below = 0, above = 0;  // data in [x_min, m_b) and in [m_b, largest]
  int candidates = 0;        // breaks tried
  // The break is the highest one the window allows (kMinUpperDecades below the largest datum):
  // the likelihood's maximum lies at that edge, so the one-decade minimum, not the data, set
  // the range's lower end.
  bool break_at_limit = false;
  double log_likelihood = 0;
};
// The fit on the data >= xmin (any order; data <= 0 or not finite are left out); no bootstrap.
BrokenPowerLawFit fit_broken_power_law(std::vector<double> data, double xmin, int min_segment = kMinSegment,
                                       double min_upper_decades = kMinUpperDecades);

// fit_power_law and, above its x_min, fit_broken_power_law, with one bootstrap for both: each
// resample redoes the x_min scan and then the break scan.
struct TailFits {
  PowerLawFit mle;
  BrokenPowerLawFit large;
};
TailFits fit_tails(std::vector<double> data, int min_tail = 10, int bootstrap = 200, uint64_t seed = 1);

// A bootstrap whose standard deviation exceeds this many times the half 16 - 84 % range of its
// resamples (equal for a normal spread) is heavy-tailed: a few resamples fell far off, on another
// KS minimum of x_min, and its standard deviation depends on how many happen to (the resampling's
// own seed changed it by up to 8x at such points of docs/reproduction.md). Reports mark it.
inline constexpr double kHeavyTailedBootstrap = 1.5;
inline bool heavy_tailed(double sd, double half68) { return sd > kHeavyTailedBootstrap * half68; }
// Half the 16 - 84 % range of the values (linear interpolation between order statistics).
double half_range68(std::vector<double> values);

// Bootstrap of a pooled fit by its groups (the runs of a sweep point): resample whole groups with
// replacement, pool them, redo the whole fit (x_min included). The fragments of one run are not
// independent (their masses add up to the solid's, and one run's state shapes all of them), so
// resampling fragments as in fit_power_law can misstate a pooled fit's spread, either way;
// resampling runs does not assume they are (a cluster bootstrap). Data <= 0 or not finite are left
// out, as in fit_power_law; resamples that cannot be fitted are skipped.
struct GroupBootstrap {
  int resamples = 0;             // resamples fitted
  double beta_err = 0;           // standard deviation of their exponents (0 with fewer than 2)
  double beta_half68 = 0;        // half the 16 - 84 % range of their exponents
  int large_resamples = 0;       // of them, those whose broken power law could be fitted
  double beta_large_err = 0;     // standard deviation of their beta_large (0 with fewer than 2)
  double beta_large_half68 = 0;  // half the 16 - 84 % range of their beta_large
};
GroupBootstrap group_bootstrap(const std::vector<std::vector<double>>& groups, int min_tail = 10, int bootstrap = 200,
                               uint64_t seed = 2);

struct BrokenFractionBin {
  double low = 0, high = 0;  // s/l bin edges
  int beams = 0, broken = 0;
  double fraction = 0;  // broken / beams in the bin (NaN without beams)
  double p = 0;         // the paper's p(s/l) = b * fraction, integrating to p0 = N_broken / N (NaN without beams)
  double p_err = 0;     // its binomial standard error b sqrt(f (1 - f) / beams), f = (broken + 1/2) / (beams + 1)
};

// Whether p(s/l) decreases, as the paper finds it does (monotonically), over the bins holding at
// least `min_beams` beams: it rises where a bin's p lies more than two combined standard errors
// above the lowest p of the bins before it.
struct BrokenFractionTrend {
  int bins = 0;              // bins with at least min_beams beams
  double last_s_over_l = 0;  // the centre of the last of them
  bool rises = false;
  double low_s_over_l = 0, low_p = 0, low_err = 0;     // the lowest bin before the rise
  bool low_is_first = false;                           // ... is the first bin: p never falls before it rises
  double rise_s_over_l = 0, rise_p = 0, rise_err = 0;  // the first bin that rises above it
  double sigmas = 0;                                   // (rise_p - low_p) / combined standard error
  double beams_after_low = 0;                          // the share of all beams in the bins after the low one
};
BrokenFractionTrend broken_fraction_trend(const std::vector<BrokenFractionBin>& bins, int min_beams = 30);
std::vector<BrokenFractionBin> broken_fraction(const std::vector<double>& s_over_l, const std::vector<uint8_t>& broken,
                                               int bins);

// CSV text of the tables above.
std::string histogram_csv(const std::vector<HistogramBin>& all, const std::vector<HistogramBin>& multi);
std::string broken_fraction_csv(const std::vector<BrokenFractionBin>& bins);

}  // namespace fragsim

namespace fragsim {

// Everything the summary and the sweep report say about one set of fragments (one run, or
// several seeds pooled).
struct FragmentAnalysis {
  int fragments = 0;                                         // all fragments
  int singles = 0;                                           // fragments of one polygon (excluded from the fits)
  double total_mass = 0;                                     // g
  double largest_mass = 0;                                   // g
  std::vector<HistogramBin> histogram_all, histogram_multi;  // same edges
  PowerLawFit mle;                                           // on the masses of fragments of 2+ polygons
  BrokenPowerLawFit large;                                   // beta_large: its upper segment, above mle.xmin
  SlopeFit slope;                                            // the paper's fit of F_multi over [x_min, largest]
  double tail_decades = 0;                                   // log10(largest / x_min): the range the power law covers
};

inline constexpr int kHistogramBinsPerDecade = 5;

// The share of all fragments (singles too) in the fitted tail: the factor that puts the fitted
// density (beta-1)/x_min (m/x_min)^-beta on F(m)'s normalisation, which counts every fragment.
inline double tail_share(int tail, int fragments) {
  return fragments > 0 ? static_cast<double>(tail) / fragments : 1.0;
}

FragmentAnalysis analyse_fragments(const std::vector<double>& masses, const std::vector<int>& polygons,
                                   int bootstrap = 200);

}  // namespace fragsim
