// SPDX-License-Identifier: GPL-3.0-or-later
// Plots drawn by gnuplot (Debian gnuplot-nox, pngcairo terminal) from the CSV outputs.
//
// Every plot is a script kept beside its PNG (DIR/NAME.gp -> DIR/NAME.png) whose paths are
// relative to DIR, so that `cd DIR && gnuplot NAME.gp` draws it again anywhere the folder is
// moved. The draw_* functions write the script, run it in DIR and return false (having drawn
// nothing) when gnuplot is not on the PATH or fails; the *_script functions only make its text.
//
// Layout rules: the key sits inside or below the panel, never beside it; where a series has more
// than kMaxOverlaid points, each point gets its own panel (small multiples on shared axes)
// instead of overlaid curves; colours come from kPalette.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "app/lib/statistics.h"

namespace fragsim {

// The Okabe-Ito colour-blind-safe palette (Okabe & Ito 2008, "Color Universal Design") without its
// yellow (#F0E442), which is unreadable on white: blue, vermillion, bluish green, reddish purple,
// orange, sky blue, black.
inline constexpr const char* kPalette[] = {"#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#000000"};
inline constexpr size_t kPaletteSize = sizeof kPalette / sizeof kPalette[0];
// Curves one panel may overlay; a series with more points is drawn as one panel per point.
inline constexpr size_t kMaxOverlaid = 4;

// A fitted exponent as the plots show it: a power law drawn over its mass range on F(m), a
// horizontal line over the same range on the local slope, and a key entry with its value, its
// error and its method: "beta_mle = 2.11 ± 0.05 (MLE, x_min 13.6 g)". A curve draws every entry of
// its `exponents`; a second estimate (beta_large) is one more entry.
struct ExponentLine {
  std::string name;    // "beta_mle": the field it is reported as
  std::string method;  // "MLE, x_min 13.6 g": how it was fitted and over what
  double beta = NAN;
  double error = NAN;               // NaN: shown without one
  double low = 0, high = INFINITY;  // g, the fitted mass range (high infinite: to the axis' end)
  double amplitude = NAN;           // F(m) = amplitude m^-beta (1/g, m in g) over [low, high]
};
// "beta_mle = 2.11 ± 0.05 (MLE, x_min 13.6 g)"; without an error "... (no error; MLE, ...)".
std::string exponent_label(const ExponentLine& line);
// beta_mle's line: the tail's fitted density, tail_share (beta-1)/x_min (m/x_min)^-beta, from
// x_min to the largest fragment; `error` as reported (NaN: none).
ExponentLine mle_exponent_line(const PowerLawFit& fit, int fragments, double largest_mass, double error);
// beta_large's line: the upper segment of the broken power law, over [m_b, largest], anchored on
// the histogram's bins there (the fit's own normalisation is that of the truncated tail); `error`
// as reported (NaN: none).
ExponentLine large_exponent_line(const BrokenPowerLawFit& fit, const std::vector<HistogramBin>& bins, double error);
// The amplitude of F(m) = A m^-beta closest, in least squares of ln F, to the non-empty bins
// whose centres lie in [low, high], for an estimate that fits a slope but no normalisation
// (NaN without such a bin).
double anchored_amplitude(const std::vector<HistogramBin>& bins, double beta, double low, double high);

// The exponential fit of the tail above x_min (PowerLawFit::exp_lambda), drawn on F(m) as
// tail_share lambda exp(-lambda (m - x_min)) and keyed with lambda and its error lambda/sqrt(n)
// (the inverse Fisher information of the exponential's maximum likelihood, n fragments).
struct ExponentialLine {
  double lambda = 0;  // 1/g; <= 0: none
  double lambda_err = NAN;
  double low = 0, high = INFINITY;  // g
  double tail_share = 1;
};
ExponentialLine exponential_line(const PowerLawFit& fit, int fragments, double largest_mass);
std::string exponential_label(const ExponentialLine& line);

// The local slope -d ln F / d ln m between consecutive non-empty bins i < j (empty bins between
// them skipped): -(ln F_j - ln F_i) / (ln c_j - ln c_i), at the geometric mean of the bins'
// centres c = sqrt(low high). On log bins of equal width in ln m, an exact power law m^-beta gives
// beta exactly, whether F is sampled at the centres or averaged over the bins (both scale as
// c^-beta). Its error treats the counts as Poisson: sqrt(1/N_i + 1/N_j) / (ln c_j - ln c_i).
// Where it levels off at large m is the paper's exponent "in the limit of large fragments".
struct LocalSlope {
  double mass_low = 0, mass_high = 0;  // g, the two bins' centres
  double mass = 0;                     // g, their geometric mean
  double slope = 0, slope_err = 0;
  int count_low = 0, count_high = 0;
};
std::vector<LocalSlope> local_slopes(const std::vector<HistogramBin>& bins);
std::string local_slope_csv(const std::vector<LocalSlope>& slopes);
// histogram.csv's fragments of 2+ polygons (columns mass_low_g, mass_high_g, count_multi,
// F_multi_per_g), as local_slopes takes them; empty when the file cannot be read.
std::vector<HistogramBin> read_multi_histogram(const std::string& path);

// One point's curve. Paths are relative to the plot's folder.
struct PlotCurve {
  std::string label;      // the point: "breaking.t_eps = 0.03"
  std::string csv;        // histogram.csv or broken_fraction.csv
  std::string slope_csv;  // local_slope.csv (the local-slope plot)
  std::vector<ExponentLine> exponents;
  ExponentialLine exponential;  // lambda > 0: drawn too
  double paper_beta = NAN;      // the paper's exponent here: a reference line on the local slope
};

// `path` relative to `dir` (both as given, from the current folder): how a script in dir names it.
std::string path_relative_to(const std::string& dir, const std::string& path);

bool gnuplot_available();
// Writes DIR/NAME.gp and runs `gnuplot NAME.gp` in DIR (its output file lands there); where
// gnuplot fails, removes the script again and returns false.
bool draw_plot(const std::string& dir, const std::string& name, const std::string& script);

// F(m) of fragments of 2+ polygons on log-log axes, with the fitted lines.
std::string mass_histogram_script(const std::vector<PlotCurve>& curves, const std::string& png,
                                  const std::string& title);
// log F against linear m (the paper's Fig. 9b, for breaking in compression) with the
// exponential fit, whose straight line it is here.
std::string semilog_histogram_script(const std::vector<PlotCurve>& curves, const std::string& png,
                                     const std::string& title);
// -d ln F / d ln m against m, with each exponent as a horizontal line over its range.
std::string local_slope_script(const std::vector<PlotCurve>& curves, const std::string& png, const std::string& title);
// p(s/l), normalised so that it integrates to the broken fraction p0, with binomial errors.
std::string broken_fraction_script(const std::vector<PlotCurve>& curves, const std::string& png,
                                   const std::string& title);

// DIR/NAME.gp and DIR/NAME.png of the scripts above.
bool draw_mass_histograms(const std::vector<PlotCurve>& curves, const std::string& dir, const std::string& name,
                          const std::string& title);
bool draw_semilog_histograms(const std::vector<PlotCurve>& curves, const std::string& dir, const std::string& name,
                             const std::string& title);
bool draw_local_slopes(const std::vector<PlotCurve>& curves, const std::string& dir, const std::string& name,
                       const std::string& title);
bool draw_broken_fractions(const std::vector<PlotCurve>& curves, const std::string& dir, const std::string& name,
                           const std::string& title);

// The quoted gnuplot string of s ('...', a quote doubled).
std::string gnuplot_quoted(const std::string& s);
// The script's opening: the terminal, UTF-8, the output file (relative) and a comment saying how
// to rerun it. `size` as pngcairo takes it: "900,700".
std::string script_preamble(const std::string& png, const std::string& size, const std::string& what);

}  // namespace fragsim
