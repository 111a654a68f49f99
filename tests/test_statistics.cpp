// SPDX-License-Identifier: GPL-3.0-or-later
// Fragment statistics (app/statistics.h) on samples with known distributions.
#include "app/lib/statistics.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "sim/random.h"

namespace fragsim {
namespace {

// Inverse-CDF samples of a continuous power law p(x) ~ x^-alpha for x >= xmin.
std::vector<double> power_law_sample(double alpha, double xmin, int n, uint64_t seed) {
  Random rng(seed);
  std::vector<double> x(n);
  for (double& v : x) v = xmin * std::pow(1 - rng.uniform(), -1 / (alpha - 1));
  return x;
}

std::vector<double> exponential_sample(double lambda, double offset, int n, uint64_t seed) {
  Random rng(seed);
  std::vector<double> x(n);
  for (double& v : x) v = offset - std::log(1 - rng.uniform()) / lambda;
  return x;
}

// The MLE's standard error is (alpha - 1)/sqrt(n) (Clauset et al. 2009, eq. 3.2): with n = 2000
// and alpha = 2 that is 0.022; we allow 4 of them (x_min is also estimated).
TEST(Statistics, PowerLawExponentRecovered) {
  const PowerLawFit fit = fit_power_law(power_law_sample(2.0, 5.0, 2000, 3), 10, 50);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.beta, 2.0, 4 * 0.022);
  EXPECT_NEAR(fit.xmin, 5.0, 2.0);  // near the true x_min
  // The bootstrap error is about the theoretical one.
  EXPECT_GT(fit.beta_err, 0.5 * 0.022);
  EXPECT_LT(fit.beta_err, 3 * 0.022);
  EXPECT_GT(fit.llr, 0);  // a power law is preferred over an exponential
  EXPECT_LT(fit.llr_p, 0.01);
  EXPECT_GT(fit.llr_full, 0);
  EXPECT_LT(fit.llr_full_p, 0.01);
}

// Power law above 20, uniform noise below: the KS choice of x_min finds the break.
TEST(Statistics, XminFoundAboveContamination) {
  std::vector<double> x = power_law_sample(2.5, 20.0, 1500, 5);
  Random rng(9);
  for (int k = 0; k < 800; ++k) x.push_back(1 + 19 * rng.uniform());
  const PowerLawFit fit = fit_power_law(x, 10, 0);
  ASSERT_TRUE(fit.valid);
  EXPECT_GT(fit.xmin, 14);
  EXPECT_LT(fit.xmin, 40);
  EXPECT_NEAR(fit.beta, 2.5, 4 * 1.5 / std::sqrt(1500.0));
}

// Exponential data: over the whole range the likelihood ratio favours the exponential. (At the
// power law's own KS x_min it cannot tell: the KS choice slides into the far tail, where a steep
// power law, beta ~ 5-7, fits a short exponential tail as well; measured p ~ 0.1-0.6.)
TEST(Statistics, ExponentialFavouredForExponentialData) {
  const PowerLawFit fit = fit_power_law(exponential_sample(0.1, 5.0, 2000, 7), 10, 0);
  ASSERT_TRUE(fit.valid);
  EXPECT_LT(fit.llr_full, 0);
  EXPECT_LT(fit.llr_full_p, 1e-6);
  EXPECT_GT(fit.beta, 3.5);                // the steep local slope of the far tail
  EXPECT_NEAR(fit.exp_lambda, 0.1, 0.02);  // the tail of an exponential is exponential
}

// The bootstrap is deterministic for a seed.
TEST(Statistics, BootstrapDeterministic) {
  const auto x = power_law_sample(2.0, 1.0, 300, 1);
  EXPECT_EQ(fit_power_law(x, 10, 30, 4).beta_err, fit_power_law(x, 10, 30, 4).beta_err);
}

// The bootstrap by runs (group_bootstrap) sees what the bootstrap by fragments cannot: fragments
// of one run that are not independent. 16 runs of one power law (alpha = 2, x_min = 1), each run 20
// independent masses taken 10 times over (its fragments alike): 3200 masses, but only 320
// independent ones. With x_min held fixed, resampling runs would measure (alpha - 1) / sqrt(320) =
// 0.056 (Clauset et al. eq. 3.2) and resampling fragments (alpha - 1) / sqrt(3200) = 0.018,
// sqrt(10) = 3.2 times less; x_min chosen again in each resample widens both. Over 60 other data
// seeds (2026-12-18): by fragments 0.019 - 0.146 (median 0.029), by runs 0.050 - 0.154 (median
// 0.083), their ratio 0.96 - 5.8 (median 2.7; 95 % within 1.1 - 5.7). For this seed they are 0.025
// and 0.084, ratio 3.4 (the assertions below are for this seed: the test is deterministic);
// resampling fragments in place of runs would give a ratio near 1 (the next test: 0.48 - 1.23
// over 60 seeds).
TEST(Statistics, BootstrapByRunsSeesFragmentsThatAreNotIndependent) {
  std::vector<std::vector<double>> runs;
  std::vector<double> pooled;
  for (int r = 0; r < 16; ++r) {
    runs.emplace_back();
    for (double m : power_law_sample(2.0, 1.0, 20, 100 + r))
      for (int copy = 0; copy < 10; ++copy) runs.back().push_back(m);
    pooled.insert(pooled.end(), runs.back().begin(), runs.back().end());
  }
  const PowerLawFit fragments = fit_power_law(pooled, 10, 200);
  ASSERT_TRUE(fragments.valid);
  const GroupBootstrap by_run = group_bootstrap(runs, 10, 200);
  EXPECT_EQ(by_run.resamples, 200);
  // Within the range over data seeds above.
  EXPECT_GT(fragments.beta_err, 0.018);
  EXPECT_LT(fragments.beta_err, 0.15);
  EXPECT_GT(by_run.beta_err, 0.056 * 0.85);
  EXPECT_LT(by_run.beta_err, 0.16);
  EXPECT_GT(by_run.beta_err, 2 * fragments.beta_err);
  // Not heavy-tailed: the resamples' exponents spread about normally.
  EXPECT_FALSE(heavy_tailed(by_run.beta_err, by_run.beta_half68)) << by_run.beta_half68;
}

// Runs drawn alike (16 x 200 masses of one power law, alpha = 2): resampling runs or fragments
// measures the same spread, (alpha - 1) / sqrt(3200) = 0.018 plus x_min's share. From 16 runs the
// spread by runs is itself uncertain by about 1 / sqrt(2 x 15) = 18 % (and low by sqrt(15/16));
// over 60 data seeds (2026-12-18) the ratio by runs / by fragments was 0.48 - 1.23 (median 0.88,
// 95 % within 0.63 - 1.20). For this seed it is 1.01; we allow 0.55 - 1.4, wider than that 95 %.
TEST(Statistics, BootstrapByRunsMatchesByFragmentsForLikeRuns) {
  std::vector<std::vector<double>> runs;
  std::vector<double> pooled;
  for (int r = 0; r < 16; ++r) {
    runs.push_back(power_law_sample(2.0, 1.0, 200, 300 + r));
    pooled.insert(pooled.end(), runs.back().begin(), runs.back().end());
  }
  const PowerLawFit fit = fit_power_law(pooled, 10, 200);
  const GroupBootstrap by_run = group_bootstrap(runs, 10, 200);
  EXPECT_GT(by_run.beta_err, fit.beta_err * 0.55);
  EXPECT_LT(by_run.beta_err, fit.beta_err * 1.4);
  // Deterministic for a seed; one run resamples to itself, so it has no spread.
  EXPECT_EQ(group_bootstrap(runs, 10, 50, 7).beta_err, group_bootstrap(runs, 10, 50, 7).beta_err);
  const GroupBootstrap one = group_bootstrap({runs[0]}, 10, 20);
  EXPECT_EQ(one.resamples, 20);
  EXPECT_NEAR(one.beta_err, 0.0, 1e-12);
  // Nothing to fit: no resamples, no spread.
  EXPECT_EQ(group_bootstrap({}, 10, 20).resamples, 0);
  EXPECT_EQ(group_bootstrap({{1.0, 2.0}}, 10, 20).resamples, 0);
}

// half_range68 is half the 16 - 84 % range: the standard deviation of a normal sample (2000
// values of sd 1: within 0.1, the quantiles' standard error being ~0.03). A sample with 5 % of
// its values far off (at +10) has a standard deviation of ~2.4 but the same half-range (~1.05):
// heavy-tailed. A pure power law's bootstrap (3000 masses, alpha = 2) is not.
TEST(Statistics, HeavyTailedBootstrapIsRecognised) {
  Random rng(21);
  std::vector<double> normal(2000), mixed;
  for (double& v : normal) {
    const double u1 = 1 - rng.uniform(), u2 = rng.uniform();
    v = std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);  // Box-Muller
  }
  EXPECT_NEAR(half_range68(normal), 1.0, 0.1);
  double mean = 0, var = 0;
  for (double v : normal) mean += v / normal.size();
  for (double v : normal) var += (v - mean) * (v - mean) / (normal.size() - 1);
  EXPECT_FALSE(heavy_tailed(std::sqrt(var), half_range68(normal)));
  mixed = normal;
  for (size_t k = 0; k < mixed.size(); k += 20) mixed[k] = 10;
  mean = var = 0;
  for (double v : mixed) mean += v / mixed.size();
  for (double v : mixed) var += (v - mean) * (v - mean) / (mixed.size() - 1);
  EXPECT_NEAR(std::sqrt(var), 2.4, 0.2);
  EXPECT_NEAR(half_range68(mixed), 1.05, 0.15);
  EXPECT_TRUE(heavy_tailed(std::sqrt(var), half_range68(mixed)));
  EXPECT_EQ(half_range68({}), 0.0);
  EXPECT_EQ(half_range68({3.0}), 0.0);
  EXPECT_NEAR(half_range68({1.0, 2.0}), 0.5 * (0.84134 - 0.15866), 1e-12);
  const PowerLawFit pure = fit_power_law(power_law_sample(2.0, 1.0, 3000, 11), 10, 200);
  ASSERT_TRUE(pure.valid);
  EXPECT_GT(pure.beta_half68, 0.0);
  EXPECT_FALSE(heavy_tailed(pure.beta_err, pure.beta_half68)) << pure.beta_err << " " << pure.beta_half68;
}

// F(m) integrates to 1 over all bins (it is a density normalised by the fragment count), and
// log bins are anchored at powers of ten.
TEST(Statistics, HistogramIsNormalisedDensity) {
  const auto x = power_law_sample(2.0, 3.0, 1000, 2);
  double low = 1e300, high = 0;
  for (double v : x) low = std::min(low, v), high = std::max(high, v);
  const auto edges = log_bin_edges(low, high, 5);
  EXPECT_NEAR(std::log10(edges.front()) * 5, std::round(std::log10(edges.front()) * 5), 1e-9);
  const auto bins = histogram(x, edges, static_cast<double>(x.size()));
  double integral = 0;
  int count = 0;
  for (const auto& b : bins) integral += b.density * (b.high - b.low), count += b.count;
  EXPECT_EQ(count, 1000);
  EXPECT_NEAR(integral, 1.0, 1e-12);
}

// The slope fit recovers the exponent of an exact power-law density.
TEST(Statistics, SlopeOfExactPowerLaw) {
  std::vector<HistogramBin> bins;
  for (int k = 0; k < 10; ++k) {
    const double lo = std::pow(10.0, k / 5.0), hi = std::pow(10.0, (k + 1) / 5.0);
    bins.push_back({lo, hi, 5, 3.0 * std::pow(std::sqrt(lo * hi), -2.2)});
  }
  const SlopeFit fit = fit_slope(bins, 0, 1e9);
  ASSERT_TRUE(fit.valid);
  EXPECT_NEAR(fit.beta, 2.2, 1e-12);
  EXPECT_NEAR(fit.beta_err, 0.0, 1e-9);
  EXPECT_EQ(fit.bins, 10);
}

// p(s/l) is the paper's b N_broken(s/l) / N(s/l) (its Eq. "fraction"), b such that its integral is
// p0 = N_broken/N (docs/model.md#broken-fraction).
TEST(Statistics, BrokenFractionIntegratesToP0) {
  std::vector<double> s;
  std::vector<uint8_t> broken;
  Random rng(4);
  for (int k = 0; k < 1000; ++k) {
    s.push_back(1.5 * rng.uniform());
    broken.push_back(rng.uniform() > s.back() / 1.5 ? 1 : 0);  // thin beams break more
  }
  const auto bins = broken_fraction(s, broken, 10);
  double integral = 0;
  int n_broken = 0;
  for (const auto& b : bins) integral += b.p * (b.high - b.low), n_broken += b.broken;
  EXPECT_NEAR(integral, n_broken / 1000.0, 1e-12);
  EXPECT_GT(bins.front().fraction, bins.back().fraction);
  for (const auto& b : bins) EXPECT_NEAR(b.p / b.fraction, bins.front().p / bins.front().fraction, 1e-12);
}

// A breaking that does not depend on s/l gives a flat p(s/l), however the beams are spread over
// s/l: here one beam in five breaks in every bin, and the bins hold 10, 20, .. 100 beams (the
// broken beams' density over s/l, which this column once held, would rise tenfold across them).
// A bin without beams has no p (NaN: an empty CSV cell) and is left out of the normalisation.
TEST(Statistics, BrokenFractionIsFlatWhenBreakingIgnoresTheShape) {
  std::vector<double> s;
  std::vector<uint8_t> broken;
  for (int k = 0; k < 10; ++k)
    for (int m = 0; m < 10 * (k + 1); ++m) s.push_back(0.1 * k + 0.05), broken.push_back(m % 5 == 0 ? 1 : 0);
  s.push_back(1.2), broken.push_back(0);  // one beam in the last of 12 bins, bins[11]; bins[10] (1.0 .. 1.1) is empty
  const auto bins = broken_fraction(s, broken, 12);
  ASSERT_EQ(bins.size(), 12u);
  const double width = 1.2 / 12, p0 = 110.0 / 551.0;
  // Integral of b * 0.2 over the ten bins (the last bin's fraction is 0) is p0.
  for (int k = 0; k < 10; ++k) EXPECT_NEAR(bins[k].p, p0 / (10 * width), 1e-12) << k;
  EXPECT_TRUE(std::isnan(bins[10].p));
  EXPECT_TRUE(std::isnan(bins[10].fraction));
  EXPECT_EQ(bins[11].p, 0.0);
  const std::string csv = broken_fraction_csv(bins);
  EXPECT_NE(csv.find(",0,0,,,\n"), std::string::npos) << csv;  // bins[10]: no beams, empty fraction, p and error
  // The standard error: b sqrt(f (1 - f) / N) with f = (broken + 1/2) / (N + 1); bins[0]: 2 of 10.
  const double b = bins[0].p / bins[0].fraction, f = 2.5 / 11;
  EXPECT_NEAR(bins[0].p_err, b * std::sqrt(f * (1 - f) / 10), 1e-15);
  EXPECT_GT(bins[11].p_err, 0.0) << "one unbroken beam is not an exact 0";
}

// The trend check: a p(s/l) that falls and then rises by more than two combined standard errors
// is caught at the first bin that does, measured from the lowest bin before it; bins with fewer
// than min_beams beams are ignored; a flat or falling one does not rise.
TEST(Statistics, BrokenFractionTrendFindsARise) {
  auto bins_of = [](const std::vector<std::pair<int, int>>& beams_broken) {
    std::vector<double> s;
    std::vector<uint8_t> broken;
    for (size_t k = 0; k < beams_broken.size(); ++k)
      for (int m = 0; m < beams_broken[k].first; ++m)
        s.push_back(0.1 * static_cast<double>(k) + 0.05), broken.push_back(m < beams_broken[k].second ? 1 : 0);
    return broken_fraction(s, broken, static_cast<int>(beams_broken.size()));
  };
  // Fractions 0.8, 0.6, 0.4, 0.4, 0.7 (1000 beams each): a rise at the fifth bin, from the third.
  const BrokenFractionTrend rise =
      broken_fraction_trend(bins_of({{1000, 800}, {1000, 600}, {1000, 400}, {1000, 400}, {1000, 700}}));
  EXPECT_TRUE(rise.rises);
  EXPECT_EQ(rise.bins, 5);
  EXPECT_NEAR(rise.low_s_over_l, 0.225, 1e-9);  // bins of 0.09 (0 .. the largest s/l, 0.45)
  EXPECT_NEAR(rise.rise_s_over_l, 0.405, 1e-9);
  EXPECT_GT(rise.sigmas, 10);
  EXPECT_NEAR(rise.beams_after_low, 0.4, 1e-12);
  EXPECT_FALSE(rise.low_is_first);
  EXPECT_TRUE(broken_fraction_trend(bins_of({{1000, 400}, {1000, 500}})).low_is_first);
  // Falling, with a last bin of 10 beams all broken (below min_beams = 30): no rise.
  const BrokenFractionTrend falling = broken_fraction_trend(bins_of({{1000, 800}, {1000, 600}, {1000, 400}, {10, 10}}));
  EXPECT_FALSE(falling.rises);
  EXPECT_EQ(falling.bins, 3);
  // A rise within the errors: 0.40 then 0.42 of 400 beams (2 standard errors are ~0.07).
  EXPECT_FALSE(broken_fraction_trend(bins_of({{400, 160}, {400, 168}})).rises);
}

// Masses within an ulp or so of a bin edge, at both ends, are counted: all four of them.
TEST(Statistics, HistogramKeepsMassesAtTheEdges) {
  const std::vector<double> x = {std::pow(10.0, 0.4) * (1 - 1e-10), 5, 20, 100 * (1 + 1e-10)};
  const auto edges = log_bin_edges(x.front(), x.back(), 5);
  const auto bins = histogram(x, edges, 4);
  int count = 0;
  double integral = 0;
  for (const auto& b : bins) count += b.count, integral += b.density * (b.high - b.low);
  EXPECT_EQ(count, 4);
  EXPECT_NEAR(integral, 1.0, 1e-12);
  EXPECT_LE(edges.front(), x.front());
  EXPECT_GE(edges.back(), x.back());
  // A mass on an edge opens no empty bin beyond it.
  const auto exact = log_bin_edges(std::pow(10.0, 0.4), 100, 5);
  EXPECT_EQ(exact.front(), std::pow(10.0, 0.4));
  EXPECT_EQ(exact.back(), 100.0);
  EXPECT_EQ(exact.size(), 9u);
}

// Reference: CSN's fit by a plain scan of every distinct candidate in rank order, without
// shortcuts, ties to the smaller x_min, in the fit's arithmetic (so alpha and the KS distance can
// be compared bit for bit).
struct FullScan {
  double alpha = 0, xmin = 0, ks = INFINITY;
};
FullScan full_rank_order_scan(std::vector<double> x, int min_tail) {
  std::sort(x.begin(), x.end());
  const size_t n = x.size();
  std::vector<double> log_x(n), suffix(n + 1, 0.0);
  for (size_t k = 0; k < n; ++k) log_x[k] = std::log(x[k]);
  for (size_t k = n; k-- > 0;) suffix[k] = suffix[k + 1] + log_x[k];
  FullScan best;
  for (size_t start = 0; start + min_tail <= n; ++start) {
    if (start > 0 && x[start] == x[start - 1]) continue;
    const double tail = static_cast<double>(n - start);
    const double log_sum = suffix[start] - tail * log_x[start];
    if (!(log_sum > 0)) continue;
    const double alpha = 1 + tail / log_sum;
    double ks = 0;
    for (size_t k = start; k < n; ++k) {
      const double model = 1 - std::exp((1 - alpha) * (log_x[k] - log_x[start]));
      ks = std::max(ks, std::max(std::abs(model - static_cast<double>(k - start) / tail),
                                 std::abs(static_cast<double>(k - start + 1) / tail - model)));
    }
    if (ks < best.ks) best = {alpha, x[start], ks};
  }
  return best;
}

// x_min is the KS minimiser over every distinct candidate, also for data sets with thousands of
// them (a scan thinned to 400 of these ~2990 candidates, as before, picked 4.97544 instead of 4.9669).
// Within the work limit every candidate is scanned; beyond it, kXminScanBudget / n of them, and
// the fit says how many of how many.
TEST(Statistics, XminScanIsThinnedOnlyBeyondItsBudget) {
  const PowerLawFit small = fit_power_law(power_law_sample(2.3, 14.0, 5500, 21), 10, 0);
  EXPECT_EQ(small.candidates, 5491);
  EXPECT_EQ(small.scanned, 5491);
  const PowerLawFit large = fit_power_law(power_law_sample(2.3, 14.0, 20000, 22), 10, 0);
  EXPECT_EQ(large.candidates, 19991);
  EXPECT_EQ(large.scanned, static_cast<int>(kXminScanBudget / 20000));
  EXPECT_NEAR(large.beta, 2.3, 4 * 1.3 / std::sqrt(20000.0 * 0.5));
}

TEST(Statistics, XminScansEveryCandidate) {
  std::vector<double> x = power_law_sample(2.0, 5.0, 2000, 11);
  Random rng(12);
  for (int k = 0; k < 1000; ++k) x.push_back(1 + 4 * rng.uniform());
  const PowerLawFit fit = fit_power_law(x, 10, 0);
  ASSERT_TRUE(fit.valid);
  EXPECT_EQ(fit.xmin, full_rank_order_scan(x, 10).xmin);
}

// The scan's shortcuts (candidates visited coarse-first, each stopped once it cannot win) give
// exactly the full scan's fit: alpha, x_min and the KS distance, bit for bit, on power laws above
// contamination, on masses rounded to few values (many equal data and candidates), on pure power
// laws and on resamples with replacement. A scan stopped 3 % early fails it, and so does one that
// skips the coarse candidates; two candidates at exactly the same distance do not occur in these
// data, so the tie rule is the full scan's by its construction, not by this test.
TEST(Statistics, XminShortcutsGiveTheFullScansFit) {
  for (uint64_t seed = 1; seed <= 24; ++seed) {
    std::vector<double> x = power_law_sample(1.6 + 0.05 * static_cast<double>(seed), 5.0, 1500, 100 + seed);
    Random rng(200 + seed);
    if (seed <= 12) {
      for (int k = 0; k < 500; ++k) x.push_back(1 + 4 * rng.uniform());  // contamination below x_min
      if (seed % 3 == 0)
        for (double& v : x) v = std::round(v);  // few distinct values
    } else if (seed > 18) {
      // A resample with replacement, as the bootstrap draws: many equal data.
      const std::vector<double> original(x.begin(), x.begin() + 600);
      for (double& v : x) v = original[static_cast<size_t>(rng.uniform() * 600)];
    }  // seeds 13-18: a pure power law, whose best x_min lies among the first candidates
    const FullScan reference = full_rank_order_scan(x, 10);
    const PowerLawFit fit = fit_power_law(x, 10, 0);
    ASSERT_TRUE(fit.valid) << "seed " << seed;
    EXPECT_EQ(fit.xmin, reference.xmin) << "seed " << seed;
    EXPECT_EQ(fit.beta, reference.alpha) << "seed " << seed;
    EXPECT_EQ(fit.ks, reference.ks) << "seed " << seed;
  }
}

TEST(Statistics, AnalysisExcludesSingles) {
  std::vector<double> masses = power_law_sample(2.0, 10.0, 500, 8);
  std::vector<int> polygons(masses.size(), 3);
  for (int k = 0; k < 200; ++k) masses.push_back(1.0 + 0.01 * k), polygons.push_back(1);
  const FragmentAnalysis a = analyse_fragments(masses, polygons, 0);
  EXPECT_EQ(a.fragments, 700);
  EXPECT_EQ(a.singles, 200);
  ASSERT_TRUE(a.mle.valid);
  EXPECT_GE(a.mle.xmin, 10.0);  // singles (mass < 3) never enter the fit
  EXPECT_NEAR(a.mle.beta, 2.0, 4 * 1 / std::sqrt(500.0));
  // F(m) of the 2+ polygon fragments is normalised by all 700 fragments (docs/model.md#statistics).
  double integral_multi = 0;
  for (const auto& b : a.histogram_multi) integral_multi += b.density * (b.high - b.low);
  EXPECT_NEAR(integral_multi, 500.0 / 700.0, 1e-12);
  // The fitted density drawn over F(m), tail_share (beta-1)/x_min (m/x_min)^-beta, integrates
  // from x_min to tail_share, which lies between F_multi's integral over the bins above x_min and
  // over those reaching past it (the plots' line sits on the points).
  double above = 0, reaching = 0;
  for (const auto& b : a.histogram_multi) {
    if (b.low >= a.mle.xmin) above += b.density * (b.high - b.low);
    if (b.high > a.mle.xmin) reaching += b.density * (b.high - b.low);
  }
  const double share = tail_share(a.mle.tail, a.fragments);
  EXPECT_LE(above, share + 1e-12);
  EXPECT_GE(reaching, share - 1e-12);
}

// ---------------------------------------------------------------- beta_large (broken power law)

// A continuous broken power law, p(x) ~ (x / m_b)^-low on [x0, m_b), (x / m_b)^-high above (high > 1):
// the share below the break, and samples drawn by inverse CDF, segment by segment.
struct BrokenLaw {
  double low, high, x0, mb;
  // integral of u^-a over [r, 1] (in u = x / m_b), a != 1
  double lower_integral() const { return (1 - std::pow(x0 / mb, 1 - low)) / (1 - low); }
  double below_share() const { return lower_integral() / (lower_integral() + 1 / (high - 1)); }
};
std::vector<double> broken_power_law_sample(const BrokenLaw& law, int n, uint64_t seed) {
  Random rng(seed);
  const double r = law.x0 / law.mb, w = law.below_share();
  std::vector<double> x(n);
  for (double& v : x) {
    const double pick = rng.uniform(), u = rng.uniform();
    if (pick < w)  // lower segment: u^(1-low) runs linearly from r^(1-low) to 1
      v = law.mb * std::pow(std::pow(r, 1 - law.low) + u * (1 - std::pow(r, 1 - law.low)), 1 / (1 - law.low));
    else
      v = law.mb * std::pow(1 - u, -1 / (law.high - 1));
  }
  return x;
}

// Asymptotic standard errors of (low, high, ln m_b) for n data from the law (x0 known): the
// inverse of n times its Fisher information. The density is exp(-a(x) ln(x/m_b)) / (m_b Z), so the
// scores are those of (-ln u 1[u<1], -ln u 1[u>=1], a(x)) less their means, and the information
// is their covariance (the third: d ln p / d ln m_b = a(x) + const). Moments in t = ln u by
// Simpson's rule on the lower segment (density ~ e^((1-low) t) on [ln r, 0)) and exactly above
// (an exponential of rate high - 1). The model is regular (continuous at the break), so these are
// the errors of the maximum-likelihood fit as n grows.
std::array<double, 3> broken_law_errors(const BrokenLaw& law, double n) {
  const double w = law.below_share(), t0 = std::log(law.x0 / law.mb);
  double norm = 0, m1 = 0, m2 = 0;
  const int steps = 20000;  // even
  for (int k = 0; k <= steps; ++k) {
    const double t = t0 * (1 - static_cast<double>(k) / steps), weight = (k == 0 || k == steps) ? 1 : (k % 2 ? 4 : 2);
    const double d = weight * std::exp((1 - law.low) * t);
    norm += d, m1 += d * t, m2 += d * t * t;
  }
  const double lower_t = m1 / norm, lower_t2 = m2 / norm;                                       // E[t], E[t^2] below
  const double upper_t = 1 / (law.high - 1), upper_t2 = 2 / ((law.high - 1) * (law.high - 1));  // above
  // f1 = -t 1[t<0], f2 = -t 1[t>=0], f3 = a(t)
  const double e1 = -w * lower_t, e2 = -(1 - w) * upper_t, e3 = w * law.low + (1 - w) * law.high;
  double info[3][3];
  info[0][0] = w * lower_t2 - e1 * e1;
  info[1][1] = (1 - w) * upper_t2 - e2 * e2;
  info[2][2] = w * law.low * law.low + (1 - w) * law.high * law.high - e3 * e3;
  info[0][1] = info[1][0] = -e1 * e2;  // E[f1 f2] = 0
  info[0][2] = info[2][0] = -w * law.low * lower_t - e1 * e3;
  info[1][2] = info[2][1] = -(1 - w) * law.high * upper_t - e2 * e3;
  // Diagonal of the inverse by cofactors.
  const double det = info[0][0] * (info[1][1] * info[2][2] - info[1][2] * info[1][2]) -
                     info[0][1] * (info[0][1] * info[2][2] - info[1][2] * info[0][2]) +
                     info[0][2] * (info[0][1] * info[1][2] - info[1][1] * info[0][2]);
  const double c0 = (info[1][1] * info[2][2] - info[1][2] * info[1][2]) / det;
  const double c1 = (info[0][0] * info[2][2] - info[0][2] * info[0][2]) / det;
  const double c2 = (info[0][0] * info[1][1] - info[0][1] * info[0][1]) / det;
  return {std::sqrt(c0 / n), std::sqrt(c1 / n), std::sqrt(c2 / n)};
}

// The fit recovers both exponents and the break of known broken power laws, to 4 asymptotic
// standard errors each (broken_law_errors: the inverse Fisher information at this n; a normal
// estimate lies beyond 4 of them with probability 6e-5). The laws: steeper below, as the
// simulations' F(m) (a crossover near 30-40 g, docs/model.md#beta-large); flatter below; and a
// large difference. x_min is given as the smallest datum (the sample's lower end, known here).
// Checked once over 40 other seeds of the first and the last law: the mean deviations were within
// 0.3 of these errors and their RMS 0.9 (the errors are right; the fit is not biased beyond that).
// For seed 41 the first law's beta and break lie 2.7 and 2.4 errors off (correlated: a higher
// break, a flatter upper segment), the others within 0.7.
// Also a check of the errors themselves: for a single power law above a known break the error
// of the exponent is (high - 1) / sqrt(n above) (Clauset et al. eq. 3.2), and the broken law's,
// with the break unknown, can be no smaller (it comes out equal: above the break the law is a
// Pareto whose shape does not depend on where the break is).
TEST(Statistics, BrokenPowerLawRecoversBothExponentsAndTheBreak) {
  struct Case {
    BrokenLaw law;
    int n;
    uint64_t seed;
  };
  for (const Case& c : {Case{{2.5, 2.0, 10, 35}, 5000, 41}, Case{{1.5, 2.5, 1, 20}, 5000, 42},
                        Case{{3.0, 1.8, 5, 50}, 10000, 43}, Case{{2.2, 1.9, 10, 40}, 20000, 44}}) {
    const std::vector<double> x = broken_power_law_sample(c.law, c.n, c.seed);
    const BrokenPowerLawFit fit = fit_broken_power_law(x, *std::min_element(x.begin(), x.end()));
    const std::array<double, 3> err = broken_law_errors(c.law, c.n);
    SCOPED_TRACE(testing::Message() << "law " << c.law.low << "/" << c.law.high << " break " << c.law.mb << ": errors "
                                    << err[0] << " " << err[1] << " " << err[2]);
    ASSERT_TRUE(fit.valid);
    EXPECT_GE(err[1], (1 - 1e-9) * (c.law.high - 1) / std::sqrt(c.n * (1 - c.law.below_share())));
    EXPECT_NEAR(fit.beta_low, c.law.low, 4 * err[0]);
    EXPECT_NEAR(fit.beta, c.law.high, 4 * err[1]);
    EXPECT_NEAR(std::log(fit.break_mass), std::log(c.law.mb), 4 * err[2]);
    EXPECT_EQ(fit.below + fit.above, c.n);
    EXPECT_EQ(fit.largest, *std::max_element(x.begin(), x.end()));
    EXPECT_GE(std::log10(fit.largest / fit.break_mass), kMinUpperDecades);
  }
}

// A pure power law has no break: the fit puts one where the likelihood happens to gain most, and
// both segments then estimate the one exponent. Its bootstrap (the whole fit redone, x_min and
// break included) measures that selection too, so beta_large lies within 3 of its bootstrap
// errors, and that error is at least 0.8 times that of a power law fitted above a known break,
// (alpha - 1) / sqrt(n above) (0.8: the bootstrap's own scatter at 100 resamples is ~7 %).
TEST(Statistics, BetaLargeOfAPurePowerLaw) {
  const double alpha = 2.2;
  const TailFits fits = fit_tails(power_law_sample(alpha, 3.0, 2000, 45), 10, 100);
  ASSERT_TRUE(fits.mle.valid);
  ASSERT_TRUE(fits.large.valid);
  EXPECT_EQ(fits.large.xmin, fits.mle.xmin);
  EXPECT_EQ(fits.large.bootstrap, 100);
  EXPECT_GE(fits.large.beta_err, 0.8 * (alpha - 1) / std::sqrt(fits.large.above));
  EXPECT_NEAR(fits.large.beta, alpha, 3 * fits.large.beta_err);
  EXPECT_NEAR(fits.large.beta_low, alpha, 4 * (alpha - 1) / std::sqrt(fits.large.below) + 3 * fits.large.beta_err);
  // fit_power_law's results are those of fit_tails (one bootstrap serves both).
  const std::vector<double> small = power_law_sample(alpha, 3.0, 500, 49);
  const PowerLawFit mle = fit_power_law(small, 10, 20);
  EXPECT_EQ(mle.beta, fit_tails(small, 10, 20).mle.beta);
  EXPECT_EQ(mle.beta_err, fit_tails(small, 10, 20).mle.beta_err);
}

// Too few data for two segments of kMinSegment, or less than kMinUpperDecades of mass above any
// break: no fit (valid = false), never a number.
TEST(Statistics, BetaLargeNeedsEnoughFragments) {
  const std::vector<double> few = power_law_sample(2.0, 1.0, 2 * kMinSegment - 1, 46);
  EXPECT_FALSE(fit_broken_power_law(few, 1.0).valid);
  std::vector<double> narrow;  // 200 data spread over less than a decade
  for (int k = 0; k < 200; ++k) narrow.push_back(10 + 0.4 * k);
  EXPECT_FALSE(fit_broken_power_law(narrow, 10).valid);
  EXPECT_FALSE(fit_broken_power_law({}, 1).valid);
  EXPECT_FALSE(fit_broken_power_law(power_law_sample(2.0, 1.0, 500, 47), 0).valid);  // x_min must be > 0
  const TailFits none = fit_tails(few, 10, 20);
  EXPECT_FALSE(none.large.valid);
  EXPECT_EQ(none.large.bootstrap, 0);
  // Data below x_min are left out.
  std::vector<double> x = power_law_sample(2.0, 5.0, 1000, 48);
  const BrokenPowerLawFit clean = fit_broken_power_law(x, 5.0);
  for (int k = 0; k < 300; ++k) x.push_back(1 + 0.01 * k);
  const BrokenPowerLawFit mixed = fit_broken_power_law(x, 5.0);
  EXPECT_EQ(mixed.beta, clean.beta);
  EXPECT_EQ(mixed.break_mass, clean.break_mass);
}

// break_at_limit: where the true break lies less than a decade below the largest datum, the
// one-decade minimum keeps the fit's break below it; the likelihood, rising towards the true
// break, then peaks at the window's top edge, which the flag reports. Law: 1.5 below a break at
// 100 g, 4 above (x0 = 1 g), 3000 data: about 300 lie above the break and the largest of them is
// near 100 * 300^(1/3) ~ 670 g, under a decade above it. The control: 2.5 below a break at 10 g
// and 2.0 above, whose upper segment spans over two decades, must not set the flag.
TEST(Statistics, BreakAtTheOneDecadeLimitIsFlagged) {
  const std::vector<double> near_top = broken_power_law_sample({1.5, 4.0, 1, 100}, 3000, 61);
  const BrokenPowerLawFit at_limit = fit_broken_power_law(near_top, 1.0);
  ASSERT_TRUE(at_limit.valid);
  EXPECT_LT(at_limit.break_mass, 100.0);
  EXPECT_TRUE(at_limit.break_at_limit) << "break " << at_limit.break_mass << ", largest " << at_limit.largest;
  const std::vector<double> wide = broken_power_law_sample({2.5, 2.0, 1, 10}, 3000, 62);
  const BrokenPowerLawFit inside = fit_broken_power_law(wide, 1.0);
  ASSERT_TRUE(inside.valid);
  EXPECT_FALSE(inside.break_at_limit) << "break " << inside.break_mass << ", largest " << inside.largest;
}

// The bootstrap by runs measures beta_large's spread too; one run has none; deterministic.
TEST(Statistics, BootstrapByRunsOfBetaLarge) {
  std::vector<std::vector<double>> runs;
  for (int r = 0; r < 8; ++r) runs.push_back(broken_power_law_sample({2.5, 2.0, 10, 35}, 300, 500 + r));
  const GroupBootstrap by_run = group_bootstrap(runs, 10, 50);
  EXPECT_EQ(by_run.large_resamples, 50);
  EXPECT_GT(by_run.beta_large_err, 0);
  EXPECT_GT(by_run.beta_large_half68, 0);
  EXPECT_EQ(group_bootstrap(runs, 10, 10, 9).beta_large_err, group_bootstrap(runs, 10, 10, 9).beta_large_err);
  EXPECT_NEAR(group_bootstrap({runs[0]}, 10, 20).beta_large_err, 0.0, 1e-12);
}

}  // namespace
}  // namespace fragsim
