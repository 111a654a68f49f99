// SPDX-License-Identifier: GPL-3.0-or-later
// Sections: labels and lines | local slopes | files and gnuplot | the scripts.
#include "app/lib/plots.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "app/lib/format.h"
#include "app/lib/output.h"

namespace fragsim {
namespace fs = std::filesystem;

// ---------------------------------------------------------------- labels and lines

std::string exponent_label(const ExponentLine& line) {
  std::string text = line.name + " = " + format_fixed(line.beta, 2);
  if (std::isfinite(line.error)) return text + " ± " + format_fixed(line.error, 2) + " (" + line.method + ")";
  return text + " (no error; " + line.method + ")";
}

ExponentLine mle_exponent_line(const PowerLawFit& fit, int fragments, double largest_mass, double error) {
  ExponentLine line;
  line.name = "beta_mle";
  line.method = "MLE, x_min " + format_general(fit.xmin, 3) + " g";
  if (!fit.valid || !(fit.xmin > 0)) return line;
  line.beta = fit.beta;
  line.error = error;
  line.low = fit.xmin;
  line.high = largest_mass > fit.xmin ? largest_mass : INFINITY;
  // tail_share (beta-1)/x_min (m/x_min)^-beta = A m^-beta: F(m) counts every fragment, singles too.
  line.amplitude = tail_share(fit.tail, fragments) * (fit.beta - 1) / fit.xmin * std::pow(fit.xmin, fit.beta);
  return line;
}

ExponentLine large_exponent_line(const BrokenPowerLawFit& fit, const std::vector<HistogramBin>& bins, double error) {
  ExponentLine line;
  line.name = "beta_large";
  line.method = "broken power law, above " + format_general(fit.break_mass, 3) + " g";
  if (!fit.valid || !(fit.break_mass > 0)) return line;
  line.beta = fit.beta;
  line.error = error;
  line.low = fit.break_mass;
  line.high = fit.largest > fit.break_mass ? fit.largest : INFINITY;
  line.amplitude = anchored_amplitude(bins, fit.beta, line.low, line.high);
  return line;
}

double anchored_amplitude(const std::vector<HistogramBin>& bins, double beta, double low, double high) {
  double sum = 0;  // of ln F + beta ln c: ln A for each bin
  int n = 0;
  for (const HistogramBin& b : bins) {
    const double centre = std::sqrt(b.low * b.high);
    if (b.count > 0 && b.density > 0 && centre >= low && centre <= high)
      sum += std::log(b.density) + beta * std::log(centre), ++n;
  }
  return n > 0 ? std::exp(sum / n) : NAN;
}

ExponentialLine exponential_line(const PowerLawFit& fit, int fragments, double largest_mass) {
  ExponentialLine line;
  if (!fit.valid || !(fit.exp_lambda > 0)) return line;
  line.lambda = fit.exp_lambda;
  line.lambda_err = fit.tail > 0 ? fit.exp_lambda / std::sqrt(fit.tail) : NAN;
  line.low = fit.xmin;
  line.high = largest_mass > fit.xmin ? largest_mass : INFINITY;
  line.tail_share = tail_share(fit.tail, fragments);
  return line;
}

std::string exponential_label(const ExponentialLine& line) {
  std::string text = "exponential, lambda = " + format_general(line.lambda, 3);
  if (std::isfinite(line.lambda_err)) text += " ± " + format_general(line.lambda_err, 2);
  return text + " /g (MLE, m >= " + format_general(line.low, 3) + " g)";
}

// ---------------------------------------------------------------- local slopes

std::vector<LocalSlope> local_slopes(const std::vector<HistogramBin>& bins) {
  std::vector<LocalSlope> slopes;
  const HistogramBin* previous = nullptr;  // the last non-empty bin
  for (const HistogramBin& b : bins) {
    if (!(b.count > 0 && b.density > 0)) continue;
    if (previous) {
      LocalSlope s;
      s.mass_low = std::sqrt(previous->low * previous->high);
      s.mass_high = std::sqrt(b.low * b.high);
      s.mass = std::sqrt(s.mass_low * s.mass_high);
      const double d_ln_m = std::log(s.mass_high / s.mass_low);
      s.slope = -std::log(b.density / previous->density) / d_ln_m;
      s.slope_err = std::sqrt(1.0 / previous->count + 1.0 / b.count) / d_ln_m;
      s.count_low = previous->count;
      s.count_high = b.count;
      slopes.push_back(s);
    }
    previous = &b;
  }
  return slopes;
}

namespace {
void local_slope_columns(CsvRow& r, const LocalSlope& s) {
  r("mass_low_g", s.mass_low)("mass_high_g", s.mass_high)("mass_g", s.mass)("local_slope", s.slope)(
      "local_slope_err", s.slope_err)("count_low", s.count_low)("count_high", s.count_high);
}
}  // namespace

std::string local_slope_csv(const std::vector<LocalSlope>& slopes) { return csv_text(slopes, local_slope_columns); }

std::vector<HistogramBin> read_multi_histogram(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line)) return {};
  std::map<std::string, size_t> column;
  {
    std::stringstream header(line);
    std::string name;
    for (size_t k = 0; std::getline(header, name, ','); ++k) column[name] = k;
  }
  for (const char* needed : {"mass_low_g", "mass_high_g", "count_multi", "F_multi_per_g"})
    if (!column.count(needed)) return {};
  std::vector<HistogramBin> bins;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream row(line);
    for (std::string cell; std::getline(row, cell, ',');) cells.push_back(cell);
    const auto number = [&](const char* name) {
      const size_t k = column[name];
      return k < cells.size() && !cells[k].empty() ? std::strtod(cells[k].c_str(), nullptr) : 0.0;
    };
    bins.push_back({number("mass_low_g"), number("mass_high_g"), static_cast<int>(number("count_multi")),
                    number("F_multi_per_g")});
  }
  return bins;
}

// ---------------------------------------------------------------- files and gnuplot

std::string path_relative_to(const std::string& dir, const std::string& path) {
  const fs::path base = fs::absolute(dir).lexically_normal(), target = fs::absolute(path).lexically_normal();
  return target.lexically_relative(base).string();
}

bool gnuplot_available() { return std::system("command -v gnuplot > /dev/null 2>&1") == 0; }

namespace {
// s in single quotes for the shell.
std::string shell_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}
}  // namespace

bool draw_plot(const std::string& dir, const std::string& name, const std::string& script) {
  write_file_atomic(dir, name + ".gp", script);
  const std::string command = "cd " + shell_quoted(dir) + " && gnuplot " + shell_quoted(name + ".gp") + " 2> /dev/null";
  if (std::system(command.c_str()) == 0) return true;
  std::error_code ec;  // no script is kept without its PNG
  fs::remove(fs::path(dir) / (name + ".gp"), ec);
  return false;
}

std::string gnuplot_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

std::string script_preamble(const std::string& png, const std::string& size, const std::string& what) {
  const std::string script = fs::path(png).replace_extension(".gp").filename().string();
  return "# " + what + "\n# Written by fragsim; paths are relative to this folder: cd here and run `gnuplot " + script +
         "` to draw " + fs::path(png).filename().string() + " again.\n" + "set terminal pngcairo size " + size +
         " enhanced font 'DejaVu Sans,11'\nset encoding utf8\n" + "set output " + gnuplot_quoted(png) +
         "\nset datafile separator ','\nset samples 400\n";
}

// ---------------------------------------------------------------- the scripts
namespace {

std::string colour(size_t k) { return "lc rgb '" + std::string(kPalette[k % kPaletteSize]) + "'"; }
// Dash types of a curve's exponents, in order, and of its exponential.
const char* const kExponentDash[] = {"dt 2", "dt 4", "dt 5"};
constexpr const char* kExponentialDash = "dt 3";

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", x);
  return text;
}
// The condition that m lies in [low, high] (high infinite: no upper end).
std::string in_range(double low, double high) {
  return "x >= " + number(low) + (std::isfinite(high) ? " && x <= " + number(high) : "");
}

bool drawable(const ExponentLine& e) { return std::isfinite(e.beta) && std::isfinite(e.amplitude) && e.low > 0; }

// The plot terms of one curve on F(m): its data (keyed data_title), its exponents, its exponential.
std::string histogram_terms(const PlotCurve& c, size_t k, const std::string& data_title) {
  std::string terms = gnuplot_quoted(c.csv) + " every ::1 using 3:($7 > 0 ? $7 : 1/0) with linespoints " + colour(k) +
                      " pt 7 ps 0.8 title " + gnuplot_quoted(data_title) + " noenhanced";
  for (size_t e = 0; e < c.exponents.size(); ++e) {
    const ExponentLine& line = c.exponents[e];
    if (!drawable(line)) continue;
    terms += ", \\\n  (" + in_range(line.low, line.high) + " ? " + number(line.amplitude) + " * x**(-" +
             number(line.beta) + ") : 1/0) with lines " + colour(k) + " " + kExponentDash[e % 3] + " lw 2 title " +
             gnuplot_quoted(exponent_label(line)) + " noenhanced";
  }
  const ExponentialLine& x = c.exponential;
  if (x.lambda > 0) {
    // tail_share lambda exp(-lambda (m - x_min)): the exponential's density over the same tail.
    terms += ", \\\n  (" + in_range(x.low, x.high) + " ? " + number(x.tail_share * x.lambda) + " * exp(-" +
             number(x.lambda) + " * (x - " + number(x.low) + ")) : 1/0) with lines " + colour(k) + " " +
             kExponentialDash + " lw 2 title " + gnuplot_quoted(exponential_label(x)) + " noenhanced";
  }
  return terms;
}

std::string slope_terms(const PlotCurve& c, size_t k, const std::string& data_title) {
  std::string terms = gnuplot_quoted(c.slope_csv) + " every ::1 using 3:4:5 with yerrorlines " + colour(k) +
                      " pt 7 ps 0.8 title " + gnuplot_quoted(data_title) + " noenhanced";
  for (size_t e = 0; e < c.exponents.size(); ++e) {
    const ExponentLine& line = c.exponents[e];
    if (!std::isfinite(line.beta) || !(line.low > 0)) continue;
    terms += ", \\\n  (" + in_range(line.low, line.high) + " ? " + number(line.beta) + " : 1/0) with lines " +
             colour(k) + " " + kExponentDash[e % 3] + " lw 2 title " + gnuplot_quoted(exponent_label(line)) +
             " noenhanced";
  }
  if (std::isfinite(c.paper_beta))
    terms += ", \\\n  " + number(c.paper_beta) + " with lines lc rgb '#555555' dt 3 lw 1.5 title " +
             gnuplot_quoted("paper: beta = " + format_fixed(c.paper_beta, 2)) + " noenhanced";
  return terms;
}

std::string broken_fraction_terms(const PlotCurve& c, size_t k, const std::string& data_title) {
  return gnuplot_quoted(c.csv) + " every ::1 using 3:7:8 with yerrorlines " + colour(k) + " pt 7 ps 0.8 title " +
         gnuplot_quoted(data_title) + " noenhanced";
}

// Commands that set lo/hi of an axis from a column over every curve's file, so that small
// multiples share their axes. `column` is a gnuplot using-expression, undefined (1/0) where a row
// does not count.
std::string shared_range(const std::vector<std::string>& files, const std::string& column, const std::string& var) {
  std::string out = var + "_lo = 1e300\n" + var + "_hi = -1e300\n";
  for (const std::string& file : files)
    out += "STATS_records = 0\nstats " + gnuplot_quoted(file) + " every ::1 using (" + column +
           ") nooutput\nif (STATS_records > 0) { " + var + "_lo = (STATS_min < " + var + "_lo ? STATS_min : " + var +
           "_lo); " + var + "_hi = (STATS_max > " + var + "_hi ? STATS_max : " + var + "_hi) }\n";
  return out;
}

struct Layout {
  size_t columns = 1, rows = 1;
};
Layout small_multiples(size_t n) {
  Layout l;
  l.columns = n <= 4 ? 2 : n <= 9 ? 3 : 4;
  l.rows = (n + l.columns - 1) / l.columns;
  return l;
}

// One panel that overlays the curves (key below it), or, with more than kMaxOverlaid, one panel
// per curve on shared axes (each keyed inside, at `inside_key`). `axes` sets the axes; `ranges`
// (small multiples only) computes the shared x_lo .. y_hi and sets the ranges from them.
std::string panels(const std::vector<PlotCurve>& curves, const std::string& png, const std::string& title,
                   const std::string& what, const std::string& axes, const std::string& inside_key,
                   const std::string& ranges, const std::string& panel_data_title,
                   const std::function<std::string(const PlotCurve&, size_t, const std::string&)>& terms) {
  std::ostringstream g;
  if (curves.size() <= kMaxOverlaid) {
    g << script_preamble(png, "900,760", what) << axes << "set title " << gnuplot_quoted(title) << " noenhanced\n"
      << "set key below left Left reverse horizontal maxcols 2 font ',10' spacing 1.1\n";
    for (size_t k = 0; k < curves.size(); ++k) g << (k ? ", \\\n  " : "plot ") << terms(curves[k], k, curves[k].label);
    g << "\n";
    return g.str();
  }
  const Layout l = small_multiples(curves.size());
  g << script_preamble(png, std::to_string(470 * l.columns) + "," + std::to_string(400 * l.rows + 40), what)
    << "# One panel per point (more than " << kMaxOverlaid << " would overlap), on shared axes.\n"
    << axes << ranges << "set key " << inside_key << " Left reverse opaque box lc rgb '#bbbbbb' font ',9' samplen 2\n"
    << "set multiplot layout " << l.rows << "," << l.columns << " title " << gnuplot_quoted(title)
    << " noenhanced font ',13'\n";
  for (size_t k = 0; k < curves.size(); ++k)
    g << "set title " << gnuplot_quoted(curves[k].label) << " noenhanced\nplot "
      << terms(curves[k], 0, panel_data_title) << "\n";
  g << "unset multiplot\n";
  return g.str();
}

std::vector<std::string> files_of(const std::vector<PlotCurve>& curves, bool slope) {
  std::vector<std::string> files;
  for (const PlotCurve& c : curves) files.push_back(slope ? c.slope_csv : c.csv);
  return files;
}

const char* const kMassAxes =
    "set logscale xy\nset format y '10^{%L}'\nset grid\nset xlabel 'fragment mass m (g)'\n"
    "set ylabel 'F(m) (1/g), fragments of 2+ polygons'\n";
// Log ranges: the data's, widened by a factor each way.
const char* const kMassRanges = "set xrange [x_lo / 1.5 : x_hi * 1.5]\nset yrange [y_lo / 3 : y_hi * 3]\n";

}  // namespace

std::string mass_histogram_script(const std::vector<PlotCurve>& curves, const std::string& png,
                                  const std::string& title) {
  const std::vector<std::string> files = files_of(curves, false);
  return panels(
      curves, png, title,
      "F(m) of fragments of 2+ polygons (log-log, columns 3 and 7 of the histogram CSV) with the fitted "
      "power laws over their ranges",
      kMassAxes, "inside top right",
      shared_range(files, "$7 > 0 ? $3 : 1/0", "x") + shared_range(files, "$7 > 0 ? $7 : 1/0", "y") + kMassRanges,
      "F(m)", [](const PlotCurve& c, size_t k, const std::string& t) { return histogram_terms(c, k, t); });
}

std::string semilog_histogram_script(const std::vector<PlotCurve>& curves, const std::string& png,
                                     const std::string& title) {
  const std::vector<std::string> files = files_of(curves, false);
  return panels(curves, png, title,
                "log F(m) against linear m (the paper's Fig. 9b): an exponential is a straight line here",
                "set logscale y\nset format y '10^{%L}'\nset grid\nset xlabel 'fragment mass m (g)'\n"
                "set ylabel 'F(m) (1/g), fragments of 2+ polygons'\nset xrange [0:*]\n",
                "inside top right",
                shared_range(files, "$7 > 0 ? $3 : 1/0", "x") + shared_range(files, "$7 > 0 ? $7 : 1/0", "y") +
                    "set xrange [0 : x_hi * 1.05]\nset yrange [y_lo / 3 : y_hi * 3]\n",
                "F(m)", [](const PlotCurve& c, size_t k, const std::string& t) { return histogram_terms(c, k, t); });
}

std::string local_slope_script(const std::vector<PlotCurve>& curves, const std::string& png, const std::string& title) {
  const std::vector<std::string> files = files_of(curves, true);
  return panels(curves, png, title,
                "Local slope -d ln F / d ln m of F(m) (fragments of 2+ polygons) between consecutive non-empty log "
                "bins, at the geometric mean of their centres, with Poisson errors sqrt(1/N_i + 1/N_j) / ln(c_j / "
                "c_i) (columns 3, 4, 5 of local_slope.csv); its plateau at large m is the paper's beta",
                "set logscale x\nset grid\nset xlabel 'fragment mass m (g)'\n"
                "set ylabel 'local slope -d ln F / d ln m'\nset yrange [-2<*:*<8]\n",
                "inside top left",
                shared_range(files, "$3", "x") + shared_range(files, "$4", "y") +
                    "set xrange [x_lo / 1.5 : x_hi * 1.5]\n"
                    "set yrange [(y_lo > -2 ? y_lo : -2) - 0.5 : (y_hi < 8 ? y_hi : 8) + 0.5]\n",
                "local slope ± Poisson error",
                [](const PlotCurve& c, size_t k, const std::string& t) { return slope_terms(c, k, t); });
}

std::string broken_fraction_script(const std::vector<PlotCurve>& curves, const std::string& png,
                                   const std::string& title) {
  const std::vector<std::string> files = files_of(curves, false);
  return panels(
      curves, png, title,
      "p(s/l), normalised so that it integrates to the broken fraction p0, with binomial standard errors "
      "(columns 3, 7, 8 of the broken-fraction CSV)",
      "set grid\nset xlabel 's/l (beam section / length)'\nset ylabel 'p(s/l), integral = p_0'\nset yrange [0:*]\n",
      "inside top right", shared_range(files, "$7 + $8", "y") + "set xrange [0:*]\nset yrange [0 : y_hi * 1.1]\n",
      "p(s/l) ± binomial error",
      [](const PlotCurve& c, size_t k, const std::string& t) { return broken_fraction_terms(c, k, t); });
}

namespace {
bool draw(const std::vector<PlotCurve>& curves, const std::string& dir, const std::string& name,
          const std::string& script) {
  return !curves.empty() && gnuplot_available() && draw_plot(dir, name, script);
}
}  // namespace

bool draw_mass_histograms(const std::vector<PlotCurve>& curves, const std::string& dir, const std::string& name,
                          const std::string& title) {
  return draw(curves, dir, name, mass_histogram_script(curves, name + ".png", title));
}
bool draw_semilog_histograms(const std::vector<PlotCurve>& curves, const std::string& dir, const std::string& name,
                             const std::string& title) {
  return draw(curves, dir, name, semilog_histogram_script(curves, name + ".png", title));
}
bool draw_local_slopes(const std::vector<PlotCurve>& curves, const std::string& dir, const std::string& name,
                       const std::string& title) {
  return draw(curves, dir, name, local_slope_script(curves, name + ".png", title));
}
bool draw_broken_fractions(const std::vector<PlotCurve>& curves, const std::string& dir, const std::string& name,
                           const std::string& title) {
  return draw(curves, dir, name, broken_fraction_script(curves, name + ".png", title));
}

}  // namespace fragsim
