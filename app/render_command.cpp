// Sections: argument parsing | render_sequence (threads) | render_command (CLI, mp4) |
// figures_command (the paper's figures, gnuplot plots).
#include "app/render_command.h"

#include <nlohmann/json.hpp>

#include <fstream>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <limits>
#include <filesystem>
#include <future>
#include <map>
#include <memory>
#include <numeric>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "app/build_info.h"
#include "app/config.h"
#include "app/output.h"
#include "app/plots.h"
#include "app/statistics.h"
#include "render/offscreen_renderer.h"
#include "render/png_encoder.h"
#include "render/thread_priority.h"
#include "sim/snapshot.h"

extern char** environ;

namespace fragsim {
namespace {

using Clock = std::chrono::steady_clock;
namespace fs = std::filesystem;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// A number as a user would type it: 1e-06, 0.03, 50000.
std::string general_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

std::string frame_name(int index) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "frame_%06d.png", index);
  return buffer;
}

// Thrown on the simulation thread when the renderer has stopped, to end run_headless early.
struct RenderStopped : std::runtime_error {
  RenderStopped() : std::runtime_error("the renderer stopped") {}
};

std::string find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + program;
    if (access(candidate.c_str(), X_OK) == 0 && !fs::is_directory(candidate)) return candidate;
  }
  return "";
}

// Runs a program with arguments (no shell); returns its exit status, -1 if it could not start.
int run_program(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = 0;
  if (posix_spawnp(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  if (waitpid(pid, &status, 0) < 0) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

PngText frame_metadata(const Snapshot& s, const Config& config, const char* mode, const std::string& hash) {
  return {{"Software", build_identity()},
          {"time_s", format_exact(s.time)},
          {"step", std::to_string(s.step)},
          {"config_hash", hash},
          {"scene", config.scene.name},
          {"mode", mode}};
}

// Removes frame_NNNNNN.png files of an earlier run in dir; returns how many.
int remove_old_frames(const std::string& dir) {
  static const std::regex pattern("frame_[0-9]{6}\\.png");
  int removed = 0;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (entry.is_regular_file(ec) && std::regex_match(entry.path().filename().string(), pattern)) {
      fs::remove(entry.path(), ec);
      ++removed;
    }
  }
  return removed;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Argument parsing

int frame_every(std::optional<int> every, std::optional<double> fps, double dt) {
  if (every && *every < 1)
    throw std::invalid_argument("--every " + std::to_string(*every) + ": expected a positive number of steps");
  if (fps && !(*fps > 0 && std::isfinite(*fps)))
    throw std::invalid_argument("--fps " + general_text(*fps) + ": expected a positive rate (frames per simulated second)");
  if (every && fps)
    throw std::invalid_argument("--every " + std::to_string(*every) + " and --fps " + general_text(*fps) +
                                ": give one of them");
  if (every) return *every;
  const double period = fps ? 1.0 / *fps : 2e-5;  // s of simulated time between frames
  const double steps = std::round(period / dt);
  if (!(steps <= std::numeric_limits<int>::max()))
    throw std::invalid_argument((fps ? "--fps " + general_text(*fps) : "the default frame interval") + ": a frame every " +
                                general_text(period) + " s of simulated time is more than 2^31 - 1 steps of run.dt = " +
                                general_text(dt) + " s" + (fps ? "" : "; give --every"));
  return std::max(1, static_cast<int>(steps));
}

void parse_frame_size(const std::string& text, int* width, int* height) {
  static const std::regex pattern("([0-9]{1,5})[xX]([0-9]{1,5})");
  std::smatch m;
  const std::string expected = "expected WxH, e.g. 1000x1000, each side " + std::to_string(kMinFrameSide) + " to " +
                               std::to_string(kMaxFrameSide) + " px";
  if (!std::regex_match(text, m, pattern)) throw std::invalid_argument("--size '" + text + "': " + expected);
  const int w = std::stoi(m[1]), h = std::stoi(m[2]);
  if (w < kMinFrameSide || h < kMinFrameSide || w > kMaxFrameSide || h > kMaxFrameSide)
    throw std::invalid_argument("--size '" + text + "': " + expected);
  *width = w;
  *height = h;
}

ViewChoice parse_view(const std::string& text) {
  ViewChoice v;
  if (text == "initial") return v;
  if (text == "fit") {
    v.kind = ViewChoice::kFit;
    return v;
  }
  std::stringstream in(text);
  double c[4];
  char comma = 0;
  if (in >> c[0] >> comma && comma == ',' && in >> c[1] >> comma && comma == ',' && in >> c[2] >> comma &&
      comma == ',' && in >> c[3] && in.eof()) {
    v.kind = ViewChoice::kFixed;
    v.rect = ViewRect{c[0], c[1], c[2], c[3]};
    if (!v.rect.empty()) return v;
  }
  throw std::invalid_argument("--view '" + text + "': expected initial, fit or X0,Y0,X1,Y1 in cm with X0 < X1, Y0 < Y1");
}

double default_strain_scale(const SceneDef& scene) { return scene.physics.t_eps; }

size_t snapshot_queue_capacity(const SceneDef& scene) {
  const LatticeDef& l = scene.lattice;
  const double area = l.shape == SolidShape::kDisc ? M_PI * 0.25 * l.diameter * l.diameter : l.width * l.height;
  const double polygons = std::max(1.0, area / (l.cell * l.cell));
  // Per polygon: x, y, phi, vx, vy, omega, fragment; about 3 beams: intact, ratio, strain, 2 angles.
  const double bytes = polygons * (6 * 8 + 4 + 3 * (1 + 4 * 8));
  return static_cast<size_t>(std::clamp(256e6 / bytes, 4.0, 1024.0));
}

// ---------------------------------------------------------------------------------------------
// render_sequence

SequenceResult render_sequence(const Config& config, const SequenceSettings& settings) {
  const auto start = Clock::now();
  std::error_code ec;
  const bool folder_existed = fs::exists(settings.out_dir, ec);

  SequenceResult result;
  // Whether the renderer started: the run clears the old frames only once it has (without
  // OSMesa it fails at once, and an earlier sequence must not be lost to that).
  std::promise<bool> renderer_started;
  std::shared_future<bool> renderer_ok = renderer_started.get_future().share();
  bool renderer_reported = false;
  SnapshotQueue snapshots(settings.snapshot_capacity ? settings.snapshot_capacity
                                                    : snapshot_queue_capacity(config.scene));

  // The simulation thread first, at the caller's priority; it inherits it from this thread.
  std::exception_ptr simulation_error;
  std::thread simulation([&] {
    const double cpu0 = thread_cpu_seconds();
    try {
      RunOptions options;
      options.out_dir = settings.out_dir;
      options.progress = settings.progress;
      options.interrupt = settings.interrupt;
      RunHooks hooks;
      hooks.every = settings.every;
      hooks.on_start = [&] {
        if (!renderer_ok.get()) throw RenderStopped();
        remove_old_frames(settings.out_dir);
        remove_output(settings.out_dir, "frames.csv");
        remove_output(settings.out_dir, "frames.mp4");
      };
      hooks.on_frame = [&](const World& world) {
        if (!snapshots.push(make_snapshot(world))) throw RenderStopped();
      };
      result.run = run_headless(config, options, hooks);
    } catch (...) {
      simulation_error = std::current_exception();
    }
    result.simulation_cpu_s = thread_cpu_seconds() - cpu0;
    snapshots.close();
  });

  // Then this thread draws, at a lower priority (as do llvmpipe's and the encoder's threads,
  // which inherit it): when the cores are busy, the simulation gets them first.
  lower_thread_priority(kRenderNiceIncrement);
  std::string index = "frame,file,step,time_s\n";
  std::exception_ptr render_error;
  std::unique_ptr<PngEncoderQueue> encoder;
  try {
    OffscreenRenderer renderer(settings.width, settings.height);  // fails at once without OSMesa
    renderer_started.set_value(true);
    renderer_reported = true;
    result.renderer = renderer.description();
    const std::string hash = config_hash(config.scene);
    const std::string dir = settings.out_dir;
    encoder = std::make_unique<PngEncoderQueue>(
        [dir](const std::string& name, const std::string& png) { write_file_atomic(dir, name, png); },
        settings.encoder_capacity, settings.encoder_threads);
    DrawOptions draw = settings.draw;
    bool first = true;
    while (std::shared_ptr<const Snapshot> s = snapshots.pop()) {
      // Interrupted: the frames queued behind are dropped (the run ends after its step).
      if (settings.interrupt && *settings.interrupt) continue;
      const auto t0 = Clock::now();
      if (first) {
        if (settings.view.kind == ViewChoice::kInitial) draw.view = model_bounds(*s->model, 0.06);
        if (settings.view.kind == ViewChoice::kFixed) draw.view = settings.view.rect;
        if (settings.view.kind == ViewChoice::kFit) draw.view = ViewRect{};
        first = false;
      }
      PngEncoderQueue::Job job;
      job.name = frame_name(result.frames);
      renderer.render(*s, draw, &job.image);
      job.text = frame_metadata(*s, config, colour_mode_name(draw.mode), hash);
      result.draw_s += seconds_since(t0);
      index += std::to_string(result.frames) + "," + job.name + "," + std::to_string(s->step) + "," +
               format_exact(s->time) + "\n";
      encoder->push(std::move(job));
      ++result.frames;
    }
    encoder->finish();
  } catch (...) {
    render_error = std::current_exception();
    if (!renderer_reported) renderer_started.set_value(false);
    snapshots.close();  // the simulation's next push fails and ends the run
  }
  simulation.join();
  if (render_error) {
    // The run may have finished and written a complete summary.json before the frame failed.
    remove_output(settings.out_dir, "summary.json");
    if (!folder_existed) fs::remove(settings.out_dir, ec);  // a folder made for it, if empty
    std::rethrow_exception(render_error);
  }
  if (simulation_error) std::rethrow_exception(simulation_error);
  write_file_atomic(settings.out_dir, "frames.csv", index);
  result.encode_s = encoder->encode_seconds();
  result.draw_blocked_s = encoder->blocked_seconds();
  result.simulation_blocked_s = snapshots.blocked_seconds();
  result.wall_s = seconds_since(start);
  return result;
}

// ---------------------------------------------------------------------------------------------
// render_command

int render_command(const RenderArgs& args) {
  SequenceSettings settings;
  parse_frame_size(args.size, &settings.width, &settings.height);
  if (args.mode != "auto" && !parse_colour_mode(args.mode, &settings.draw.mode))
    throw std::invalid_argument("--mode '" + args.mode + "': expected auto, ratio, strain, fragments, speed or plain");
  settings.view = parse_view(args.view);
  // The colour scales: 0 (the default) means automatic; otherwise positive and finite.
  for (const auto& [name, value] : {std::pair{"--strain-scale", args.strain_scale}, std::pair{"--speed-scale", args.speed_scale}})
    if (!(value >= 0 && std::isfinite(value)))
      throw std::invalid_argument(std::string(name) + " " + general_text(value) + ": expected a positive number (0: automatic)");
  if (!(args.mp4_rate > 0 && std::isfinite(args.mp4_rate)))
    throw std::invalid_argument("--mp4-rate " + general_text(args.mp4_rate) + ": expected a positive number of frames per second");
  std::string ffmpeg;
  if (args.mp4) {
    ffmpeg = find_on_path("ffmpeg");
    if (ffmpeg.empty())
      throw std::runtime_error("--mp4: ffmpeg is not on the PATH (Debian: apt-get install ffmpeg); no frames written");
  }

  const std::string path = resolve_scene_path(args.config);
  // The default folder is out/<the file's stem, the scene's name>-frames.
  settings.out_dir = args.out_dir.empty() ? "out/" + fs::path(path).stem().string() + "-frames" : args.out_dir;
  const Config config = load_config_for_run(path, args.sets, settings.out_dir);
  if (args.mode == "auto")
    settings.draw.mode = config.scene.physics.breaking_enabled ? ColourMode::kRatio : ColourMode::kStrain;
  settings.every = frame_every(args.every, args.fps, config.scene.physics.dt);
  settings.interrupt = args.interrupt;
  settings.draw.strain_scale = args.strain_scale > 0 ? args.strain_scale : default_strain_scale(config.scene);
  settings.draw.speed_scale = args.speed_scale * 100;  // m/s -> cm/s
  settings.progress = !args.quiet && isatty(STDERR_FILENO);
  settings.encoder_threads = std::thread::hardware_concurrency() > 2 ? 2 : 1;

  const SequenceResult r = render_sequence(config, settings);
  const int frames = std::max(1, r.frames);
  std::printf("%s: %d frames %dx%d (%s) in %s/, one every %d steps; %lld steps, t = %.6g s, stopped by %s\n",
              config.scene.name.c_str(), r.frames, settings.width, settings.height, colour_mode_name(settings.draw.mode),
              settings.out_dir.c_str(), settings.every, static_cast<long long>(r.run.steps), r.run.sim_time_s,
              describe_stop(r.run.stop_reason).c_str());
  std::printf("timing: simulation %.2f s (waited %.2f s for the renderer), drawing %.1f ms/frame, PNG %.1f ms/frame, "
              "total %.2f s [%s]\n",
              r.run.wall_s, r.simulation_blocked_s, 1e3 * r.draw_s / frames, 1e3 * r.encode_s / frames, r.wall_s,
              r.renderer.c_str());
  if (!r.run.complete) {
    std::fprintf(stderr, "interrupted: the %d frames drawn are kept and indexed in %s/frames.csv; summary.json says "
                 "\"complete\": false%s\n", r.frames, settings.out_dir.c_str(), args.mp4 ? "; no video made" : "");
    return 130;
  }

  if (args.mp4) {
    const std::string pattern = settings.out_dir + "/frame_%06d.png", video = settings.out_dir + "/frames.mp4";
    const int status = run_program({ffmpeg, "-y", "-loglevel", "error", "-framerate", format_exact(args.mp4_rate), "-i",
                                    pattern, "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt",
                                    "yuv420p", "-crf", "18", video});
    if (status != 0) {
      std::fprintf(stderr, "error: --mp4: ffmpeg failed (exit status %d); the PNG frames are in %s/\n", status,
                   settings.out_dir.c_str());
      return 1;
    }
    std::printf("video: %s (%g frames/s)\n", video.c_str(), args.mp4_rate);
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------
// figures_command

namespace {

struct FigureSpec {
  std::string id;                     // "fig6": file names and folder
  std::string caption;                // drawn under the time
  std::string scene;                  // assets/scenes name
  std::vector<std::string> overrides;
  ColourMode mode;
  std::vector<double> times;          // s, the paper's panels
};

std::vector<FigureSpec> paper_figures() {
  return {
      {"fig6", "Fig. 6: explosion, only stretched beams break", "explosion", {"breaking.mode=stretch"},
       ColourMode::kRatio, {1e-4, 1e-3, 4e-3}},
      {"fig7", "Fig. 7: elastic waves, breaking off", "explosion", {"breaking.enabled=false"}, ColourMode::kStrain,
       {1e-5, 3e-4, 5e-4}},
      {"fig8", "Fig. 8: explosion, beams break under compression too", "explosion", {"breaking.mode=all"},
       ColourMode::kRatio, {1e-4, 1e-3, 4e-3}},
      {"fig15", "Fig. 15: impact at 400 m/s", "impact", {}, ColourMode::kRatio, {4e-4, 1.5e-3, 3e-3}},
  };
}

std::string format_ms(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%gms", t * 1e3);
  return buffer;
}

// Side-by-side composition of equally tall images.
Image side_by_side(const std::vector<Image>& panels) {
  Image out;
  for (const Image& p : panels) out.width += p.width;
  out.height = panels.empty() ? 0 : panels[0].height;
  out.rgb.assign(static_cast<size_t>(out.width) * out.height * 3, 255);
  int x = 0;
  for (const Image& p : panels) {
    for (int y = 0; y < p.height && y < out.height; ++y)
      std::copy_n(p.pixel(0, y), static_cast<size_t>(p.width) * 3, &out.rgb[(static_cast<size_t>(y) * out.width + x) * 3]);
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

// Energies against time from series.csv (columns: app/run.cpp), with gnuplot's pngcairo. The
// script is kept beside the plot (energies.gp) so that it can be edited and rerun.
// F(m) of the run's fragments at its end (the last panel) with the fitted power law (and the exponential when beams
// also break in compression, where the paper finds one), and p(s/l), from the run's outputs.
void plot_fragment_statistics(const std::string& dir, const std::string& title, const SceneDef& scene) {
  std::ifstream in(dir + "/summary.json");
  const auto summary = nlohmann::json::parse(in);
  const auto& f = summary["fragments"];
  PlotCurve curve;
  curve.csv = dir + "/histogram.csv";
  // The figure runs end at their last panel's time, by run.t_max, not by the stop rule.
  char label[96];
  std::snprintf(label, sizeof label, "fragments at t = %g ms (2+ polygons)", 1e3 * summary.value("sim_time_s", 0.0));
  curve.label = label;
  curve.beta = f["beta_mle"].is_null() ? NAN : f["beta_mle"].get<double>();
  curve.xmin = f["xmin"].is_null() ? 0 : f["xmin"].get<double>();
  curve.tail_fraction = tail_share(f["tail"].get<int>(), f["count"].get<int>());
  if (f.contains("largest_mass_g") && f["largest_mass_g"].is_number()) curve.xmax = f["largest_mass_g"];
  if (scene.physics.break_mode == BreakMode::kAll && !f["exp_lambda_per_g"].is_null())
    curve.exp_lambda = f["exp_lambda_per_g"];
  if (plot_mass_histograms({curve}, dir + "/mass_histogram.png", title + ": F(m)"))
    std::printf("wrote %s/mass_histogram.png\n", dir.c_str());
  if (plot_broken_fractions({{dir + "/broken_fraction.csv", "broken beams", NAN, 0, 1, 0}}, dir + "/broken_fraction.png",
                            title + ": p(s/l)"))
    std::printf("wrote %s/broken_fraction.png\n", dir.c_str());
}

bool plot_energies(const std::string& dir, const std::string& title) {
  const std::string absolute = fs::absolute(dir).string();
  const auto quoted = [](const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
    return out + "'";
  };
  std::ostringstream script;
  script << "# Energies against time, from series.csv (written by fragsim figures; rerun: gnuplot energies.gp)\n"
         << "set terminal pngcairo size 1200,800 enhanced font 'DejaVu Sans,16' linewidth 2\n"
         << "set output " << quoted(absolute + "/energies.png") << "\n"
         << "set datafile separator ','\n"
         << "set title " << quoted(title) << " noenhanced\n"
         << "set xlabel 'time t (ms)'\n"
         << "set ylabel 'energy (10^9 erg)'\n"
         << "set key outside right top\n"
         << "set grid\n"
         << "set autoscale xfix\n"
         << "csv = " << quoted(absolute + "/series.csv") << "\n"
         << "plot csv skip 1 using ($2*1e3):($3/1e9) with lines title 'kinetic', \\\n"
         << "     csv skip 1 using ($2*1e3):($6/1e9) with lines title 'beams (elastic)', \\\n"
         << "     csv skip 1 using ($2*1e3):($7/1e9) with lines title 'contact work', \\\n"
         << "     csv skip 1 using ($2*1e3):($8/1e9) with lines title 'broken beams', \\\n"
         << "     csv skip 1 using ($2*1e3):($9/1e9) with lines dashtype 2 lc rgb 'black' title 'total'\n";
  write_file_atomic(dir, "energies.gp", script.str());
  return run_gnuplot(script.str());
}

}  // namespace

int figures_command(const FiguresArgs& args) {
  int width = 0, height = 0;
  parse_frame_size(args.size, &width, &height);
  const std::string out = args.out_dir.empty() ? "out/figures" : args.out_dir;
  prepare_output_dir(out);
  const bool gnuplot = gnuplot_available();
  OffscreenRenderer renderer(width, height);
  if (!args.quiet) std::printf("renderer: %s\n", renderer.description().c_str());

  for (const FigureSpec& figure : paper_figures()) {
    std::vector<std::string> overrides = figure.overrides;
    const double t_last = figure.times.back();
    overrides.push_back("run.t_max=" + format_exact(t_last));
    const Config config = load_config(resolve_scene_path(figure.scene), overrides);
    const double dt = config.scene.physics.dt;
    std::vector<int64_t> steps;
    int64_t every = 0;
    for (double t : figure.times) {
      steps.push_back(std::llround(t / dt));
      every = std::gcd(every, steps.back());
    }
    std::map<int64_t, std::shared_ptr<const Snapshot>> captured;
    std::shared_ptr<const Snapshot> last;
    RunHooks hooks;
    hooks.every = static_cast<int>(std::max<int64_t>(1, every));
    hooks.on_frame = [&](const World& world) {
      last = make_snapshot(world);
      if (std::find(steps.begin(), steps.end(), world.state().step) != steps.end()) captured[world.state().step] = last;
    };
    RunOptions options;
    options.out_dir = out + "/" + figure.id;
    options.progress = !args.quiet && isatty(STDERR_FILENO);
    prepare_output_dir(options.out_dir);
    remove_old_panels(options.out_dir, figure.id);
    const RunResult run = run_headless(config, options, hooks);

    DrawOptions draw;
    draw.mode = figure.mode;
    draw.strain_scale = default_strain_scale(config.scene);
    // One view for the three panels, as in the paper: the solid and, at the last time, all but
    // the farthest 1 % of the polygons.
    draw.view = union_of(model_bounds(*last->model, 0.04), robust_bounds(*last, 0.99, 0.02));
    std::vector<Image> panels;
    for (size_t p = 0; p < figure.times.size(); ++p) {
      const char letter = static_cast<char>('a' + p);
      std::string name = figure.id + letter + "_t" + format_ms(figure.times[p]);
      std::shared_ptr<const Snapshot> s;
      if (captured.count(steps[p])) {
        s = captured[steps[p]];
      } else {
        s = last;
        name += "_stopped_at_" + format_ms(s->time);
        std::printf("%s%c: the run stopped at t = %.4g ms (%s), before the paper's %.4g ms: drawing its last state\n",
                    figure.id.c_str(), letter, s->time * 1e3, describe_stop(run.stop_reason).c_str(), figure.times[p] * 1e3);
      }
      draw.title = figure.caption;
      draw.title.insert(draw.title.find(':'), std::string("(") + letter + ")");
      Image image;
      renderer.render(*s, draw, &image);
      PngText text = frame_metadata(*s, config, colour_mode_name(draw.mode), config_hash(config.scene));
      text.emplace_back("Title", draw.title);
      write_file_atomic(options.out_dir, name + ".png", encode_png(image, text, 6));
      panels.push_back(std::move(image));
      if (!args.quiet) std::printf("wrote %s/%s.png\n", options.out_dir.c_str(), name.c_str());
    }
    write_file_atomic(options.out_dir, figure.id + ".png",
                      encode_png(side_by_side(panels), {{"Title", figure.caption}, {"Software", build_identity()}}, 6));
    if (!args.quiet) std::printf("wrote %s/%s.png (panels side by side)\n", options.out_dir.c_str(), figure.id.c_str());
    if (gnuplot) {
      if (plot_energies(options.out_dir, figure.caption))
        std::printf("wrote %s/energies.png\n", options.out_dir.c_str());
      else
        std::fprintf(stderr, "warning: gnuplot could not plot %s/energies.png\n", options.out_dir.c_str());
      if (config.scene.physics.breaking_enabled) plot_fragment_statistics(options.out_dir, figure.caption, config.scene);
    }
  }
  if (!gnuplot)
    std::fprintf(stderr, "note: gnuplot is not on the PATH (Debian: gnuplot-nox): the energy, F(m) and p(s/l) plots skipped\n");
  return 0;
}

}  // namespace fragsim
