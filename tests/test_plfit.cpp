// SPDX-License-Identifier: GPL-3.0-or-later
// beta_mle (app/lib/statistics.h) against plfit 0.9 (Debian's libplfit-dev; T. Nepusz's C
// implementation of Clauset, Shalizi & Newman 2009), on the masses of fragments of 2+ polygons
// of four runs of the paper's explosion (tests/reference/explosion_masses.csv). Built only where
// plfit is found (tests/CMakeLists.txt). The KS conventions differ (docs/model.md#plfit):
// plfit's distance is max_k |P(x_k) - k/n| over the tail's sorted data (the empirical CDF just
// below each datum), ours the two-sided max_k max(|P(x_k) - k/n|, |(k+1)/n - P(x_k)|), which adds
// the CDF's value at each datum; so at every x_min ours is plfit's or at most 1/n more.
#include <plfit.h>
#include <plfit_error.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "app/lib/statistics.h"

namespace fragsim {
namespace {

// seed -> masses (g), from the reference file (lines starting with '#' are its comments).
std::map<int, std::vector<double>> reference_masses() {
  std::ifstream in(std::string(FRAGSIM_TESTS_DIR) + "/reference/explosion_masses.csv");
  std::map<int, std::vector<double>> masses;
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::istringstream row(line);
    std::string seed, mass;
    std::getline(row, seed, ',');
    std::getline(row, mass, ',');
    masses[std::stoi(seed)].push_back(std::stod(mass));
  }
  return masses;
}

struct PlfitResult {
  double alpha, xmin, D;
};

// plfit's estimate at a fixed x_min (no finite-size correction: its default, and our estimator).
PlfitResult plfit_at(std::vector<double> x, double xmin) {
  plfit_set_error_handler(plfit_error_handler_printignore);  // an error fails a check, not the whole program
  plfit_continuous_options_t options;
  plfit_continuous_options_init(&options);
  options.finite_size_correction = 0;
  options.p_value_method = PLFIT_P_VALUE_SKIP;  // its p-value resamples; not compared here
  plfit_result_t r;
  EXPECT_EQ(plfit_estimate_alpha_continuous(x.data(), x.size(), xmin, &options, &r), PLFIT_SUCCESS);
  return {r.alpha, r.xmin, r.D};
}

// plfit's own x_min scan: every distinct datum (PLFIT_LINEAR_ONLY), or its default method.
PlfitResult plfit_scan(std::vector<double> x, plfit_continuous_method_t method) {
  plfit_set_error_handler(plfit_error_handler_printignore);
  plfit_continuous_options_t options;
  plfit_continuous_options_init(&options);
  options.finite_size_correction = 0;
  options.xmin_method = method;
  options.p_value_method = PLFIT_P_VALUE_SKIP;
  plfit_result_t r;
  EXPECT_EQ(plfit_continuous(x.data(), x.size(), &options, &r), PLFIT_SUCCESS);
  return {r.alpha, r.xmin, r.D};
}

// Ours at a fixed x_min: the data >= x_min, fitted with min_tail = their count (the only
// candidate is then x_min itself).
PowerLawFit ours_at(const std::vector<double>& x, double xmin) {
  std::vector<double> tail;
  for (double v : x)
    if (v >= xmin) tail.push_back(v);
  return fit_power_law(tail, static_cast<int>(tail.size()), 0);
}

int tail_size(const std::vector<double>& x, double xmin) {
  return static_cast<int>(std::count_if(x.begin(), x.end(), [&](double v) { return v >= xmin; }));
}

TEST(Plfit, ReferenceMassesAreThere) {
  const auto masses = reference_masses();
  ASSERT_EQ(masses.size(), 4u);
  for (const auto& [seed, x] : masses) EXPECT_GT(x.size(), 100u) << "seed " << seed;
}

// (a) At the same x_min the two maximum-likelihood exponents are one formula, 1 + n / sum ln(x /
// x_min): equal to 1e-6 (rounding only). Checked at every distinct datum leaving 10 or more, and
// the two KS distances obey the convention: plfit's <= ours <= plfit's + 1/n.
TEST(Plfit, SameExponentAtTheSameXmin) {
  for (const auto& [seed, x] : reference_masses()) {
    std::vector<double> sorted = x;
    std::sort(sorted.begin(), sorted.end());
    sorted.erase(std::unique(sorted.begin(), sorted.end()), sorted.end());
    int checked = 0;
    for (double xmin : sorted) {
      const int n = tail_size(x, xmin);
      if (n < 10) break;
      const PlfitResult theirs = plfit_at(x, xmin);
      const PowerLawFit ours = ours_at(x, xmin);
      ASSERT_TRUE(ours.valid);
      EXPECT_NEAR(ours.beta, theirs.alpha, 1e-6) << "seed " << seed << ", x_min " << xmin;
      EXPECT_GE(ours.ks, theirs.D - 1e-12) << "seed " << seed << ", x_min " << xmin;
      EXPECT_LE(ours.ks, theirs.D + 1.0 / n + 1e-12) << "seed " << seed << ", x_min " << xmin;
      ++checked;
    }
    EXPECT_GT(checked, 50) << "seed " << seed;
  }
}

// (b) Each scan picks the x_min that minimises its own distance; what the conventions imply:
// - plfit's x_min minimises plfit's D over the candidates (ours among them): at our x_min plfit's
//   D is no smaller than at its own;
// - ours minimises the two-sided D over the data leaving 10 or more: at plfit's x_min (where it
//   leaves 10 or more) ours is no smaller than at ours;
// - so the minima are ordered, plfit's <= ours, and (ours <= plfit's + 1/n at every x_min) ours at
//   its x_min is at most plfit's at plfit's plus 1/n there;
// - where the two x_min agree, so do the exponents (to 1e-6).
// plfit's default method (stratified sampling of candidates) is checked to pick a candidate
// whose distance is within its linear scan's, or equal to it.
// On these four runs (2026-12-22) the two x_min agree for seeds 2-4 (10.15, 9.38, 10.32 g) and
// differ for seed 1 (plfit 13.36 g, ours 13.61 g); the test records them (RecordProperty).
TEST(Plfit, EachScanMinimisesItsOwnDistance) {
  int same = 0;
  for (const auto& [seed, x] : reference_masses()) {
    const PlfitResult theirs = plfit_scan(x, PLFIT_LINEAR_ONLY);
    const PowerLawFit ours = fit_power_law(x, 10, 0);
    ASSERT_TRUE(ours.valid);
    SCOPED_TRACE(testing::Message() << "seed " << seed << ": plfit x_min " << theirs.xmin << " alpha " << theirs.alpha
                                    << " D " << theirs.D << "; ours x_min " << ours.xmin << " beta_mle " << ours.beta
                                    << " D " << ours.ks);
    EXPECT_GE(plfit_at(x, ours.xmin).D, theirs.D - 1e-12);
    const int n_theirs = tail_size(x, theirs.xmin);
    EXPECT_LE(theirs.D, ours.ks + 1e-12);
    if (n_theirs >= 10) {  // plfit's x_min is then one of our candidates: both bounds follow
      EXPECT_GE(ours_at(x, theirs.xmin).ks, ours.ks - 1e-12);
      EXPECT_LE(ours.ks, theirs.D + 1.0 / n_theirs + 1e-12);
    }
    if (theirs.xmin == ours.xmin) {
      ++same;
      EXPECT_NEAR(theirs.alpha, ours.beta, 1e-6);
    } else {
      // A different x_min is a different tail: its exponent is plfit's at that x_min, to 1e-6.
      EXPECT_NEAR(ours_at(x, theirs.xmin).beta, theirs.alpha, 1e-6);
    }
    const PlfitResult sampled = plfit_scan(x, PLFIT_DEFAULT_CONTINUOUS_METHOD);
    EXPECT_GE(sampled.D, theirs.D - 1e-12);
    RecordProperty("seed" + std::to_string(seed), "plfit " + std::to_string(theirs.xmin) + " g, " +
                                                      std::to_string(theirs.alpha) + "; ours " +
                                                      std::to_string(ours.xmin) + " g, " + std::to_string(ours.beta));
  }
  RecordProperty("same_xmin", same);
}

// The issue's calibration (#22): the paper's explosion, seed 1, 148 fragments of 2+ polygons:
// plfit alpha 2.13656 at x_min 13.36 g, D = 0.0593; ours x_min 13.61 g, beta_mle 2.114, and at
// plfit's x_min our exponent is plfit's.
TEST(Plfit, TheIssuesSeedOne) {
  const std::vector<double> x = reference_masses().at(1);
  ASSERT_EQ(x.size(), 148u);
  const PlfitResult theirs = plfit_scan(x, PLFIT_DEFAULT_CONTINUOUS_METHOD);
  EXPECT_NEAR(theirs.alpha, 2.13656, 5e-6);
  EXPECT_NEAR(theirs.xmin, 13.36003, 5e-6);
  EXPECT_NEAR(theirs.D, 0.0593343, 5e-7);
  const PowerLawFit ours = fit_power_law(x, 10, 0);
  EXPECT_NEAR(ours.xmin, 13.61, 0.005);  // the issue's figures, to the digits it gives
  EXPECT_NEAR(ours.beta, 2.114, 0.0005);
  EXPECT_NEAR(ours_at(x, theirs.xmin).beta, 2.13656, 5e-6);
}

}  // namespace
}  // namespace fragsim
