// SPDX-License-Identifier: GPL-3.0-or-later
// The plots (app/lib/plots.h): the local slope on exact power laws, the keys' labels, the layout
// rules, and that every kept gnuplot script redraws its PNG from a copy of its folder.
#include "app/lib/plots.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "app/lib/output.h"

namespace fragsim {
namespace {
namespace fs = std::filesystem;

// Log bins of 5 per decade over [1, 1e4] g (the reports' binning, kHistogramBinsPerDecade) holding
// an exact power law F = amplitude m^-beta: averaged over each bin (as a histogram of a power-law
// density is) or, with `at_centres`, sampled at the bins' geometric centres.
std::vector<HistogramBin> power_law_bins(double beta, double amplitude, bool at_centres) {
  const std::vector<double> edges = log_bin_edges(1, 1e4, kHistogramBinsPerDecade);
  std::vector<HistogramBin> bins;
  for (size_t k = 0; k + 1 < edges.size(); ++k) {
    const double low = edges[k], high = edges[k + 1];
    const double mean = amplitude * (std::pow(high, 1 - beta) - std::pow(low, 1 - beta)) / (1 - beta) / (high - low);
    bins.push_back(
        {low, high, static_cast<int>(10 + k), at_centres ? amplitude * std::pow(low * high, -beta / 2) : mean});
  }
  return bins;
}

// On equal log bins, the bin average of m^-beta is c^-beta times the same factor in every bin
// (c the geometric centre), so consecutive bins give beta exactly, as do the sampled centres:
// the slope must equal beta to round-off (1e-12), skipping the empty bins.
TEST(Plots, LocalSlopeIsExactOnAPowerLawHistogram) {
  for (const bool at_centres : {false, true})
    for (const double beta : {1.5, 2.01, 3.7}) {
      std::vector<HistogramBin> bins = power_law_bins(beta, 0.37, at_centres);
      ASSERT_EQ(bins.size(), 20u);
      bins[7].count = 0, bins[7].density = 0;  // an empty bin: bins 6 and 8 are consecutive non-empty ones
      bins[8].count = 0, bins[8].density = 0;  // and two in a row
      const std::vector<LocalSlope> slopes = local_slopes(bins);
      ASSERT_EQ(slopes.size(), 17u) << "20 bins, 2 empty: 18 non-empty, 17 pairs";
      for (const LocalSlope& s : slopes) {
        EXPECT_NEAR(s.slope, beta, 1e-12 * beta) << "at m = " << s.mass << ", at_centres " << at_centres;
        EXPECT_NEAR(s.mass, std::sqrt(s.mass_low * s.mass_high), 1e-12 * s.mass);
      }
      // The pair across the gap: bin 6's centre to bin 9's, three bin widths (0.6 decades) apart.
      EXPECT_NEAR(slopes[6].mass_high / slopes[6].mass_low, std::pow(10.0, 0.6), 1e-9);
      EXPECT_EQ(slopes[6].count_low, 16);
      EXPECT_EQ(slopes[6].count_high, 19);
    }
}

// Poisson counts: var(ln F_i) = 1/N_i, so the slope's error is sqrt(1/N_i + 1/N_j) / ln(c_j/c_i):
// counts 100 and 25 one bin (0.2 decades) apart give sqrt(0.05) / (0.2 ln 10).
TEST(Plots, LocalSlopeErrorIsPoisson) {
  const std::vector<HistogramBin> bins = {{1, std::pow(10.0, 0.2), 100, 1.0},
                                          {std::pow(10.0, 0.2), std::pow(10.0, 0.4), 25, 0.25}};
  const std::vector<LocalSlope> slopes = local_slopes(bins);
  ASSERT_EQ(slopes.size(), 1u);
  EXPECT_NEAR(slopes[0].slope_err, std::sqrt(0.05) / (0.2 * std::log(10.0)), 1e-12);
  EXPECT_NEAR(slopes[0].slope, std::log(4.0) / (0.2 * std::log(10.0)), 1e-12);
  EXPECT_TRUE(local_slopes({}).empty());
  EXPECT_TRUE(local_slopes({bins[0]}).empty()) << "one non-empty bin: no slope";
}

// A fit that gives a slope but no normalisation is drawn through the bins: on an exact power law
// sampled at the centres the least-squares amplitude is the power law's own.
TEST(Plots, AnchoredAmplitudeOfAnExactPowerLaw) {
  const std::vector<HistogramBin> bins = power_law_bins(2.04, 0.37, true);
  EXPECT_NEAR(anchored_amplitude(bins, 2.04, 30, 300), 0.37, 1e-12);
  EXPECT_TRUE(std::isnan(anchored_amplitude(bins, 2.04, 1e5, 1e6))) << "no bin in the range";
}

TEST(Plots, KeysGiveValueErrorMethodAndRange) {
  PowerLawFit fit;
  fit.valid = true;
  fit.beta = 2.114;
  fit.xmin = 13.61;
  fit.tail = 148;
  fit.exp_lambda = 0.0123;
  const ExponentLine mle = mle_exponent_line(fit, 400, 643, 0.05);
  EXPECT_EQ(exponent_label(mle), "beta_mle = 2.11 ± 0.05 (MLE, x_min 13.6 g)");
  EXPECT_EQ(mle.low, 13.61);
  EXPECT_EQ(mle.high, 643);
  // tail_share (beta-1)/x_min (m/x_min)^-beta at m = x_min: 148/400 * 1.114/13.61.
  EXPECT_NEAR(mle.amplitude * std::pow(13.61, -2.114), 148.0 / 400 * 1.114 / 13.61, 1e-12);
  EXPECT_EQ(exponent_label(mle_exponent_line(fit, 400, 643, NAN)), "beta_mle = 2.11 (no error; MLE, x_min 13.6 g)");
  // A second estimate is one more entry, with its own method and range.
  const ExponentLine large{"beta_large", "upper segment, 30-300 g", 2.04, 0.031, 30, 300, 1.0};
  EXPECT_EQ(exponent_label(large), "beta_large = 2.04 ± 0.03 (upper segment, 30-300 g)");
  // lambda's error lambda/sqrt(n): 0.0123/sqrt(148) = 0.00101.
  const ExponentialLine exp_line = exponential_line(fit, 400, 643);
  EXPECT_NEAR(exp_line.lambda_err, 0.0123 / std::sqrt(148.0), 1e-15);
  EXPECT_EQ(exponential_label(exp_line), "exponential, lambda = 0.0123 ± 0.001 /g (MLE, m >= 13.6 g)");
  fit.valid = false;
  EXPECT_TRUE(std::isnan(mle_exponent_line(fit, 400, 643, 0.05).beta)) << "no fit: nothing drawn";
  EXPECT_EQ(exponential_line(fit, 400, 643).lambda, 0);
}

PlotCurve curve(const std::string& label, const std::string& stem) {
  PlotCurve c;
  c.label = label;
  c.csv = "pooled/" + stem + "_histogram.csv";
  c.slope_csv = "pooled/" + stem + "_local_slope.csv";
  PowerLawFit fit;
  fit.valid = true, fit.beta = 2.5, fit.xmin = 12.5, fit.tail = 50, fit.exp_lambda = 0.01;
  c.exponents = {mle_exponent_line(fit, 100, 3456.75, 0.1)};
  c.exponential = exponential_line(fit, 100, 3456.75);
  c.paper_beta = 2.01;
  return c;
}

// The fit lines span x_min .. the largest fragment only (a steep fit drawn over the whole axis fell
// to 1e-12 far beyond any data); without a largest mass they have no upper end.
TEST(Plots, FitLinesEndAtTheLargestFragment) {
  PlotCurve c = curve("run", "a");
  const std::string script = mass_histogram_script({c}, "out.png", "t");
  EXPECT_NE(script.find("x >= 12.5 && x <= 3456.75 ? "), std::string::npos) << script;
  EXPECT_NE(script.find("x**(-2.5)"), std::string::npos) << script;
  EXPECT_NE(script.find("exp(-0.01 * (x - 12.5))"), std::string::npos) << script;
  size_t ends = 0;
  for (size_t at = script.find("x <= 3456.75"); at != std::string::npos; at = script.find("x <= 3456.75", at + 1))
    ++ends;
  EXPECT_EQ(ends, 2u) << "both fit lines (power law and exponential) end there";
  c.exponents[0].high = INFINITY;
  EXPECT_NE(mass_histogram_script({c}, "out.png", "t").find("(x >= 12.5 ? "), std::string::npos);
}

// The key sits below one overlaid panel or inside each small multiple, never beside the plot;
// more than kMaxOverlaid points get a panel each; no colour of the palette is yellow.
TEST(Plots, LayoutKeyAndPalette) {
  std::vector<PlotCurve> four, seven;
  for (int k = 0; k < 7; ++k) (k < 4 ? four : seven).push_back(curve("v" + std::to_string(k), "s" + std::to_string(k)));
  seven.insert(seven.begin(), four.begin(), four.end());
  for (auto script_of : {mass_histogram_script, semilog_histogram_script, local_slope_script, broken_fraction_script}) {
    const std::string overlaid = script_of(four, "x.png", "t"), multiples = script_of(seven, "x.png", "t");
    EXPECT_EQ(overlaid.find("multiplot"), std::string::npos);
    EXPECT_NE(overlaid.find("set key below"), std::string::npos);
    EXPECT_NE(multiples.find("set multiplot layout 3,3"), std::string::npos) << "7 panels: 3 x 3";
    EXPECT_NE(multiples.find("set key inside"), std::string::npos);
    for (const std::string& s : {overlaid, multiples}) {
      EXPECT_EQ(s.find("outside"), std::string::npos);
      EXPECT_EQ(s.find("lc 5"), std::string::npos) << "gnuplot's default colour 5 is yellow";
    }
    for (size_t k = 0; k < 4; ++k) EXPECT_NE(overlaid.find(kPalette[k]), std::string::npos);
  }
  for (const char* c : kPalette) {
    // Yellow: red and green both high, blue low (Okabe-Ito's #F0E442 is left out).
    const long rgb = std::strtol(c + 1, nullptr, 16);
    const int r = rgb >> 16, g = (rgb >> 8) & 255, b = rgb & 255;
    EXPECT_FALSE(r > 200 && g > 200 && b < 120) << c;
  }
}

// The quoted strings of a gnuplot script that name an absolute path.
std::vector<std::string> absolute_paths(const std::string& script) {
  std::vector<std::string> found;
  const std::regex quoted("'([^']*)'|\"([^\"]*)\"");
  for (auto it = std::sregex_iterator(script.begin(), script.end(), quoted); it != std::sregex_iterator(); ++it) {
    const std::string s = (*it)[1].matched ? (*it)[1].str() : (*it)[2].str();
    // A file name, or a shell command gnuplot reads from ('< grep ... FILE'), naming one from / or ~.
    const bool command = !s.empty() && s[0] == '<';
    if (!s.empty() && (s[0] == '/' || s[0] == '~' || (command && std::regex_search(s, std::regex(" [/~]")))))
      found.push_back(s);
  }
  return found;
}

TEST(Plots, AbsolutePathsAreFound) {
  EXPECT_EQ(absolute_paths("plot '/tmp/a.csv' using 1:2, \"~/b.csv\"").size(), 2u);
  EXPECT_EQ(absolute_paths("plot '< grep \",on,\" /tmp/elastic.csv' using 1:5").size(), 1u);
  EXPECT_TRUE(absolute_paths("set ylabel 'local slope -d ln F / d ln m'\nplot 'pooled/a.csv'").empty());
}

bool is_png(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic, 8) == "\x89PNG\r\n\x1a\n";
}

// Draws each kind of plot from files in a folder (one point and seven), then moves the folder
// away and, in a copy of it elsewhere with the PNGs deleted, runs each kept script from the
// copy's folder: each must name no absolute path and must write its PNG again.
TEST(Plots, KeptScriptsRedrawTheirPngFromACopyOfTheFolder) {
  if (!gnuplot_available()) GTEST_SKIP() << "gnuplot is not on the PATH (Debian: gnuplot-nox)";
  const fs::path root = fs::temp_directory_path() / ("fragsim_test_plots_" + std::to_string(getpid()));
  fs::remove_all(root);
  const fs::path dir = root / "made";
  fs::create_directories(dir / "pooled");
  std::vector<PlotCurve> curves, fractions;
  for (int k = 0; k < 7; ++k) {
    const std::string stem = "s0_v" + std::to_string(k);
    const std::vector<HistogramBin> bins = power_law_bins(2 + 0.1 * k, 0.5, false);
    write_file_atomic((dir / "pooled").string(), stem + "_histogram.csv", histogram_csv(bins, bins));
    write_file_atomic((dir / "pooled").string(), stem + "_local_slope.csv", local_slope_csv(local_slopes(bins)));
    std::vector<BrokenFractionBin> broken;
    for (int b = 0; b < 20; ++b) broken.push_back({0.2 * b, 0.2 * (b + 1), 100, 30 - b, 0.3 - 0.01 * b, 0.3, 0.02});
    write_file_atomic((dir / "pooled").string(), stem + "_broken_fraction.csv", broken_fraction_csv(broken));
    curves.push_back(curve("point " + std::to_string(k), stem));
    PlotCurve fraction;
    fraction.label = curves.back().label;
    fraction.csv = "pooled/" + stem + "_broken_fraction.csv";
    fractions.push_back(fraction);
  }
  const std::vector<PlotCurve> one(curves.begin(), curves.begin() + 1),
      one_fraction(fractions.begin(), fractions.begin() + 1);
  const std::string d = dir.string();
  ASSERT_TRUE(draw_mass_histograms(one, d, "one_mass_histogram", "t"));
  ASSERT_TRUE(draw_mass_histograms(curves, d, "seven_mass_histogram", "t"));
  ASSERT_TRUE(draw_semilog_histograms(one, d, "one_mass_histogram_semilog", "t"));
  ASSERT_TRUE(draw_semilog_histograms(curves, d, "seven_mass_histogram_semilog", "t"));
  ASSERT_TRUE(draw_local_slopes(one, d, "one_local_slope", "t"));
  ASSERT_TRUE(draw_local_slopes(curves, d, "seven_local_slope", "t"));
  ASSERT_TRUE(draw_broken_fractions(one_fraction, d, "one_broken_fraction", "t"));
  ASSERT_TRUE(draw_broken_fractions(fractions, d, "seven_broken_fraction", "t"));

  const fs::path moved = root / "moved", copy = root / "elsewhere" / "copy";
  fs::rename(dir, moved);  // the folder the scripts were made in is gone
  fs::create_directories(copy.parent_path());
  fs::copy(moved, copy, fs::copy_options::recursive);
  int scripts = 0;
  for (const auto& entry : fs::directory_iterator(copy)) {
    if (entry.path().extension() != ".gp") continue;
    ++scripts;
    std::ifstream in(entry.path());
    std::stringstream text;
    text << in.rdbuf();
    EXPECT_TRUE(absolute_paths(text.str()).empty()) << entry.path() << ": " << absolute_paths(text.str()).front();
    EXPECT_EQ(text.str().find(root.string()), std::string::npos) << entry.path();
    const fs::path png = fs::path(entry.path()).replace_extension(".png");
    ASSERT_TRUE(is_png(png)) << png << " was drawn";
    fs::remove(png);
    const std::string command =
        "cd '" + copy.string() + "' && gnuplot '" + entry.path().filename().string() + "' 2> /dev/null";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
    EXPECT_TRUE(is_png(png)) << png << " redrawn by its script";
  }
  EXPECT_EQ(scripts, 8);
  fs::remove_all(root);
}

}  // namespace
}  // namespace fragsim
