// SPDX-License-Identifier: GPL-3.0-or-later
// `fragsim figures`: the paper's Figs. 6, 7, 8 and 15 as frame panels, and the gnuplot plots
// of each figure's run; and the plate experiment's strip (docs/plate.md): the final frames of
// runs at normal incidence across the transition from damage to shattering.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <regex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli/cli.h"
#include "app/frames/frame_sequence.h"
#include "app/lib/build_info.h"
#include "app/lib/format.h"
#include "app/lib/output.h"
#include "app/lib/plots.h"
#include "app/lib/statistics.h"
#include "render/offscreen_renderer.h"
#include "render/png_io.h"

namespace fragsim::cli {

namespace {

namespace fs = std::filesystem;

struct FiguresArgs {
  std::string out_dir;
  std::string size = "1000x1000";
  std::vector<std::string> only;  // figure ids to make; empty: all
  bool quiet = false;
};

// The plate strip's speeds (m/s, normal incidence, seed 1, run.t_max 5 ms as in the sweep):
// below the sweep's critical velocity (9.3 m/s at normal incidence, docs/plate-results.md), near it, above it, and
// where the disc shatters.
const double kPlateSpeeds[] = {5, 9.3, 17, 80};
constexpr double kPlateTMax = 5e-3;  // s

struct FigureSpec {
  std::string id;       // "fig6": file names and folder
  std::string caption;  // drawn under the time
  std::string scene;    // assets/scenes name
  std::vector<std::string> overrides;
  ColourMode mode;
  std::vector<double> times;  // s, the paper's panels
};

std::vector<FigureSpec> paper_figures() {
  return {
      {"fig6",
       "Fig. 6: explosion, only stretched beams break",
       "explosion",
       {"breaking.mode=stretch"},
       ColourMode::kRatio,
       {1e-4, 1e-3, 4e-3}},
      {"fig7",
       "Fig. 7: elastic waves, breaking off",
       "explosion",
       {"breaking.enabled=false"},
       ColourMode::kStrain,
       {1e-5, 3e-4, 5e-4}},
      {"fig8",
       "Fig. 8: explosion, beams break under compression too",
       "explosion",
       {"breaking.mode=all"},
       ColourMode::kRatio,
       {1e-4, 1e-3, 4e-3}},
      {"fig15", "Fig. 15: impact at 400 m/s", "impact", {}, ColourMode::kRatio, {4e-4, 1.5e-3, 3e-3}},
  };
}

std::string format_ms(double t) { return format_general(t * 1e3) + "ms"; }

// Side-by-side composition of equally tall images.
Image side_by_side(const std::vector<Image>& panels) {
  Image out;
  for (const Image& p : panels) out.width += p.width;
  out.height = panels.empty() ? 0 : panels[0].height;
  out.rgb.assign(static_cast<size_t>(out.width) * out.height * 3, 255);
  int x = 0;
  for (const Image& p : panels) {
    for (int y = 0; y < p.height && y < out.height; ++y)
      std::copy_n(p.pixel(0, y), static_cast<size_t>(p.width) * 3,
                  &out.rgb[(static_cast<size_t>(y) * out.width + x) * 3]);
    x += p.width;
  }
  return out;
}

// Removes the panels of an earlier `fragsim figures` run (their names depend on where that run
// stopped), so that the folder holds only this run's.
void remove_old_panels(const std::string& dir, const std::string& id) {
  const std::regex pattern(id + "[a-z]_t.*\\.png");
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (std::regex_match(entry.path().filename().string(), pattern)) fs::remove(entry.path(), ec);
}

// A number of summary.json's fragments, NaN where it is null or missing.
double number_or_nan(const nlohmann::json& f, const char* key) {
  return f.contains(key) && f[key].is_number() ? f[key].get<double>() : NAN;
}

// The run's power-law fit as summary.json's fragments give it.
PowerLawFit fit_from_summary(const nlohmann::json& f) {
  PowerLawFit fit;
  fit.beta = number_or_nan(f, "beta_mle");
  fit.xmin = number_or_nan(f, "xmin");
  fit.valid = std::isfinite(fit.beta) && fit.xmin > 0;
  fit.tail = f.value("tail", 0);
  fit.exp_lambda = std::isfinite(number_or_nan(f, "exp_lambda_per_g")) ? number_or_nan(f, "exp_lambda_per_g") : 0;
  return fit;
}

// beta_large's fit as summary.json gives it (not valid where it is null).
BrokenPowerLawFit large_fit_from_summary(const nlohmann::json& f) {
  BrokenPowerLawFit fit;
  fit.beta = number_or_nan(f, "beta_large");
  const auto range = f.find("large_range_g");
  if (range != f.end() && range->is_array() && range->size() == 2 && (*range)[0].is_number() &&
      (*range)[1].is_number()) {
    fit.break_mass = (*range)[0].get<double>();
    fit.largest = (*range)[1].get<double>();
  }
  fit.valid = std::isfinite(fit.beta) && fit.break_mass > 0;
  return fit;
}

// The exponents the plots draw for a run, each keyed with its value, error and method.
std::vector<ExponentLine> plotted_exponents(const nlohmann::json& f, const std::vector<HistogramBin>& multi) {
  return {mle_exponent_line(fit_from_summary(f), f.value("count", 0), number_or_nan(f, "largest_mass_g"),
                            number_or_nan(f, "beta_mle_err")),
          large_exponent_line(large_fit_from_summary(f), multi, number_or_nan(f, "beta_large_err"))};
}

// F(m) of the run's fragments at its end (the last panel) with the fitted power law, its local
// slope (local_slope.csv), p(s/l), and, when beams also break in compression (where the paper finds
// an exponential), the exponential on F(m) and the semi-log F(m) of the paper's Fig. 9b. Each PNG
// is drawn by a script beside it that names the CSVs relative to the folder.
void plot_fragment_statistics(const std::string& dir, const std::string& title, const SceneDef& scene) {
  std::ifstream in(dir + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto& f = summary["fragments"];
  const std::vector<HistogramBin> multi = read_multi_histogram(dir + "/histogram.csv");
  const std::vector<LocalSlope> slopes = local_slopes(multi);
  write_file_atomic(dir, "local_slope.csv", local_slope_csv(slopes));
  PlotCurve curve;
  // The figure runs end at their last panel's time, by run.t_max, not by the stop rule.
  curve.label = "fragments at t = " + format_general(1e3 * summary.value("sim_time_s", 0.0)) + " ms (2+ polygons)";
  curve.csv = "histogram.csv";
  curve.slope_csv = "local_slope.csv";
  curve.exponents = plotted_exponents(f, multi);
  const bool compression = scene.physics.break_mode == BreakMode::kAll;
  if (compression)
    curve.exponential = exponential_line(fit_from_summary(f), f.value("count", 0), number_or_nan(f, "largest_mass_g"));
  const auto report = [&](bool drawn, const char* name) {
    if (drawn) std::printf("wrote %s/%s.png\n", dir.c_str(), name);
  };
  report(draw_mass_histograms({curve}, dir, "mass_histogram", title + ": F(m)"), "mass_histogram");
  if (!slopes.empty())
    report(draw_local_slopes({curve}, dir, "local_slope", title + ": local slope of F(m)"), "local_slope");
  if (compression)
    report(draw_semilog_histograms({curve}, dir, "mass_histogram_semilog", title + ": F(m), semi-log (paper Fig. 9b)"),
           "mass_histogram_semilog");
  PlotCurve broken;
  broken.label = "broken beams";
  broken.csv = "broken_fraction.csv";
  report(draw_broken_fractions({broken}, dir, "broken_fraction", title + ": p(s/l)"), "broken_fraction");
}

// Energies against time from series.csv (columns: app/run.cpp), drawn by energies.gp beside it.
bool plot_energies(const std::string& dir, const std::string& title) {
  std::string script = script_preamble("energies.png", "1100,800", "Energies against time, from series.csv") +
                       "set title " + gnuplot_quoted(title) +
                       " noenhanced\n"
                       "set xlabel 'time t (ms)'\nset ylabel 'energy (10^9 erg)'\n"
                       "set key below horizontal maxcols 3 Left reverse\nset grid\nset autoscale xfix\n"
                       "csv = 'series.csv'\n";
  const char* const columns[][2] = {
      {"3", "kinetic"}, {"6", "beams (elastic)"}, {"7", "contact work"}, {"8", "broken beams"}};
  for (size_t k = 0; k < 4; ++k)
    script += std::string(k ? ", \\\n     " : "plot ") + "csv skip 1 using ($2*1e3):($" + columns[k][0] +
              "/1e9) with lines lw 2 lc rgb '" + kPalette[k] + "' title '" + columns[k][1] + "'";
  script += ", \\\n     csv skip 1 using ($2*1e3):($9/1e9) with lines lw 2 dashtype 2 lc rgb 'black' title 'total'\n";
  return draw_plot(dir, "energies", script);
}

bool wanted(const FiguresArgs& args, const std::string& id) {
  return args.only.empty() || std::find(args.only.begin(), args.only.end(), id) != args.only.end();
}

// The plate strip: one run per speed in DIR/v<speed>/ (its outputs), its last frame (fragment
// colours, captioned with the speed and summary.json's M1/M and M2/M) as DIR/plate_v<speed>.png,
// and the frames side by side as DIR/plate.png.
// Returns the exit code: 0, or 130 when a run was interrupted (the strip is then not written).
int plate_figure(const FiguresArgs& args, const std::string& out, OffscreenRenderer* renderer) {
  const std::string dir = out + "/plate";
  prepare_output_dir(dir);
  std::vector<Image> panels;
  for (double speed : kPlateSpeeds) {
    const std::string id = "v" + format_general(speed);
    const Config config = load_config(
        resolve_scene_path("plate"),
        {"plate.speed=" + format_exact(speed * 100), "plate.angle_deg=0", "run.t_max=" + format_exact(kPlateTMax)});
    std::shared_ptr<const Snapshot> last;
    RunHooks hooks;
    hooks.every = std::numeric_limits<int>::max();  // the first and the last state only
    hooks.on_frame = [&](const World& world) { last = make_snapshot(world); };
    RunOptions options;
    options.out_dir = dir + "/" + id;
    options.progress = !args.quiet && isatty(STDERR_FILENO);
    prepare_output_dir(options.out_dir);
    const RunResult run = run_headless(config, options, hooks);
    if (run.stop_reason == StopReason::kInterrupted) {
      std::fprintf(stderr, "interrupted: %s/plate.png not written\n", dir.c_str());
      return 130;
    }
    std::ifstream in(options.out_dir + "/summary.json");
    const auto fragments = nlohmann::json::parse(in)["fragments"];
    char caption[160];
    std::snprintf(caption, sizeof caption, "plate, %s m/s normal: M1/M = %.3f, M2/M = %.3f%s",
                  format_general(speed).c_str(), number_or_nan(fragments, "largest_fraction"),
                  number_or_nan(fragments, "second_largest_fraction"),
                  run.stop_reason == StopReason::kTMax ? "" : " (stop rule)");
    DrawOptions draw;
    draw.mode = ColourMode::kFragments;
    draw.title = caption;
    // Each panel its own view (the scale bar gives its cm): the solid as built and all but the
    // farthest 1 % of the polygons, with a band of the plate.
    draw.view = with_plate(union_of(model_bounds(*last->model, 0.04), robust_bounds(*last, 0.99, 0.02)), *last);
    Image image;
    renderer->render(*last, draw, &image);
    PngText text = frame_metadata(*last, config, colour_mode_name(draw.mode), config_hash(config));
    text.emplace_back("Title", draw.title);
    write_file_atomic(dir, "plate_" + id + ".png", encode_png(image, text, 6));
    if (!args.quiet) std::printf("wrote %s/plate_%s.png (%s)\n", dir.c_str(), id.c_str(), caption);
    panels.push_back(std::move(image));
  }
  write_file_atomic(dir, "plate.png",
                    encode_png(side_by_side(panels),
                               {{"Title", "A disc on a hard plate at normal incidence (docs/plate.md)"},
                                {"Software", build_identity()}},
                               6));
  if (!args.quiet) std::printf("wrote %s/plate.png (panels side by side)\n", dir.c_str());
  return 0;
}

// A figure's run, with the snapshots at the figure's times (the run's last state too, for a run
// that stopped before them).
struct FigureRun {
  Config config;
  RunResult run;
  std::vector<int64_t> steps;  // of the figure's times
  std::map<int64_t, std::shared_ptr<const Snapshot>> captured;
  std::shared_ptr<const Snapshot> last;
};

FigureRun run_figure(const FigureSpec& figure, const FiguresArgs& args, const std::string& dir) {
  FigureRun r;
  std::vector<std::string> overrides = figure.overrides;
  overrides.push_back("run.t_max=" + format_exact(figure.times.back()));
  r.config = load_config(resolve_scene_path(figure.scene), overrides);
  const double dt = r.config.scene.physics.dt;
  int64_t every = 0;
  for (double t : figure.times) {
    r.steps.push_back(std::llround(t / dt));
    every = std::gcd(every, r.steps.back());
  }
  RunHooks hooks;
  hooks.every = static_cast<int>(std::max<int64_t>(1, every));
  hooks.on_frame = [&](const World& world) {
    r.last = make_snapshot(world);
    if (std::find(r.steps.begin(), r.steps.end(), world.state().step) != r.steps.end())
      r.captured[world.state().step] = r.last;
  };
  RunOptions options;
  options.out_dir = dir;
  options.progress = !args.quiet && isatty(STDERR_FILENO);
  prepare_output_dir(dir);
  remove_old_panels(dir, figure.id);
  r.run = run_headless(r.config, options, hooks);
  return r;
}

// The figure's panels, one PNG each and side by side, in one view.
void draw_figure(const FigureSpec& figure, const FigureRun& r, const FiguresArgs& args, const std::string& dir,
                 OffscreenRenderer* renderer) {
  DrawOptions draw;
  draw.mode = figure.mode;
  draw.strain_scale = default_strain_scale(r.config.scene);
  // One view for the three panels, as in the paper: the solid and, at the last time, all but
  // the farthest 1 % of the polygons.
  draw.view = with_plate(union_of(model_bounds(*r.last->model, 0.04), robust_bounds(*r.last, 0.99, 0.02)), *r.last);
  std::vector<Image> panels;
  for (size_t p = 0; p < figure.times.size(); ++p) {
    const char letter = static_cast<char>('a' + p);
    std::string name = figure.id + letter + "_t" + format_ms(figure.times[p]);
    std::shared_ptr<const Snapshot> s;
    if (const auto at = r.captured.find(r.steps[p]); at != r.captured.end()) {
      s = at->second;
    } else {
      s = r.last;
      name += "_stopped_at_" + format_ms(s->time);
      std::printf("%s%c: the run stopped at t = %.4g ms (%s), before the paper's %.4g ms: drawing its last state\n",
                  figure.id.c_str(), letter, s->time * 1e3, describe_stop(r.run.stop_reason).c_str(),
                  figure.times[p] * 1e3);
    }
    draw.title = figure.caption;
    draw.title.insert(draw.title.find(':'), std::string("(") + letter + ")");
    Image image;
    renderer->render(*s, draw, &image);
    PngText text = frame_metadata(*s, r.config, colour_mode_name(draw.mode), config_hash(r.config));
    text.emplace_back("Title", draw.title);
    write_file_atomic(dir, name + ".png", encode_png(image, text, 6));
    panels.push_back(std::move(image));
    if (!args.quiet) std::printf("wrote %s/%s.png\n", dir.c_str(), name.c_str());
  }
  write_file_atomic(dir, figure.id + ".png",
                    encode_png(side_by_side(panels), {{"Title", figure.caption}, {"Software", build_identity()}}, 6));
  if (!args.quiet) std::printf("wrote %s/%s.png (panels side by side)\n", dir.c_str(), figure.id.c_str());
}

int figures_command(const FiguresArgs& args) {
  int width = 0, height = 0;
  parse_frame_size(args.size, &width, &height);
  const std::string out = args.out_dir.empty() ? "out/figures" : args.out_dir;
  prepare_output_dir(out);
  const bool gnuplot = gnuplot_available();
  OffscreenRenderer renderer(width, height);
  if (!args.quiet) std::printf("renderer: %s\n", renderer.description().c_str());

  for (const FigureSpec& figure : paper_figures()) {
    if (!wanted(args, figure.id)) continue;
    const std::string dir = out + "/" + figure.id;
    const FigureRun r = run_figure(figure, args, dir);
    draw_figure(figure, r, args, dir, &renderer);
    if (gnuplot) {
      if (plot_energies(dir, figure.caption))
        std::printf("wrote %s/energies.png\n", dir.c_str());
      else
        std::fprintf(stderr, "warning: gnuplot could not plot %s/energies.png\n", dir.c_str());
      if (r.config.scene.physics.breaking_enabled) plot_fragment_statistics(dir, figure.caption, r.config.scene);
    }
  }
  if (wanted(args, "plate") && plate_figure(args, out, &renderer) != 0) return 130;
  if (!gnuplot)
    std::fprintf(stderr,
                 "note: gnuplot is not on the PATH (Debian: gnuplot-nox): the energy, F(m) and p(s/l) plots skipped\n");
  return 0;
}

}  // namespace

Command add_figures(CLI::App& app) {
  auto args = std::make_shared<FiguresArgs>();
  CLI::App* figures =
      app.add_subcommand("figures", "render the paper's figures (Figs. 6, 7, 8, 15) and plots, and the plate strip");
  figures->add_option("--out", args->out_dir, "output folder (default: out/figures)")->check(kNonEmptyPath);
  figures->add_option("--size", args->size, "frame size WxH in pixels")->capture_default_str();
  figures->add_option("--only", args->only, "make only these: fig6,fig7,fig8,fig15,plate (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember({"fig6", "fig7", "fig8", "fig15", "plate"}));
  figures->add_flag("--quiet", args->quiet, "no progress bar");
  return {figures, [args] { return figures_command(*args); }};
}

}  // namespace fragsim::cli
