// SPDX-License-Identifier: GPL-3.0-or-later
// `fragsim render CONFIG`: a run and its numbered PNG frame sequence, drawn offscreen
// (app/frames/frame_sequence.h has the pipeline and its threads), optionally frames.mp4.
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "app/cli/cli.h"
#include "app/frames/frame_sequence.h"
#include "app/lib/format.h"
#include "app/lib/output.h"

extern char** environ;

namespace fragsim::cli {

namespace {

namespace fs = std::filesystem;

struct RenderArgs {
  std::string config;              // scene file or name
  std::vector<std::string> sets;   // --set overrides
  std::string out_dir;             // --out
  std::optional<int> every;        // --every N: a frame every N steps
  std::optional<double> fps;       // --fps F: frames per second of simulated time (5e4: every 20 us)
  std::string size = "1000x1000";  // --size WxH
  std::string mode = "auto";       // --mode: auto | ratio | strain | fragments | speed | plain
                                   // (auto: strain when breaking is off, else ratio)
  bool mp4 = false;                // --mp4: also write frames.mp4 when ffmpeg is on the PATH
  bool quiet = false;
  std::string view = "initial";  // --view: initial | fit | X0,Y0,X1,Y1 (cm)
  double strain_scale = 0;       // --strain-scale: |eps| at the colour bar's ends (0: automatic)
  double speed_scale = 0;        // --speed-scale: m/s at the colour bar's top (0: each frame's 99th percentile)
  double mp4_rate = 25;          // --mp4-rate: frames per second of the video
  bool allow_large = false;      // --allow-large: skip the memory check
  int threads = 1;               // --threads: of the simulation step (0: all cores)
  VtkArgs vtk;                   // --vtk-every, --vtk-compress
  // Set by a signal handler: the run ends after the current step, the frames so far are kept
  // and indexed, and summary.json says "complete": false (exit 130).
  const volatile std::sig_atomic_t* interrupt = nullptr;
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

// The options that need no scene: frame size, colour mode, view, scales, video rate; and
// ffmpeg's path when --mp4 (refused before anything runs when it is missing).
std::string check_render_options(const RenderArgs& args, SequenceSettings* settings) {
  parse_frame_size(args.size, &settings->width, &settings->height);
  if (args.mode != "auto" && !parse_colour_mode(args.mode, &settings->draw.mode))
    throw std::invalid_argument("--mode '" + args.mode + "': expected auto, ratio, strain, fragments, speed or plain");
  settings->view = parse_view(args.view);
  // The colour scales: 0 (the default) means automatic; otherwise positive and finite.
  for (const auto& [name, value] :
       {std::pair{"--strain-scale", args.strain_scale}, std::pair{"--speed-scale", args.speed_scale}})
    if (!(value >= 0 && std::isfinite(value)))
      throw std::invalid_argument(std::string(name) + " " + format_general(value) +
                                  ": expected a positive number (0: automatic)");
  if (!(args.mp4_rate > 0 && std::isfinite(args.mp4_rate)))
    throw std::invalid_argument("--mp4-rate " + format_general(args.mp4_rate) +
                                ": expected a positive number of frames per second");
  if (!args.mp4) return "";
  const std::string ffmpeg = find_on_path("ffmpeg");
  if (ffmpeg.empty())
    throw std::runtime_error("--mp4: ffmpeg is not on the PATH (Debian: apt-get install ffmpeg); no frames written");
  return ffmpeg;
}

// The settings that follow from the scene's config.
void apply_config(const RenderArgs& args, const Config& config, SequenceSettings* settings) {
  if (args.mode == "auto")
    settings->draw.mode = config.scene.physics.breaking_enabled ? ColourMode::kRatio : ColourMode::kStrain;
  settings->every = frame_every(args.every, args.fps, config.scene.physics.dt);
  settings->interrupt = args.interrupt;
  settings->allow_large = args.allow_large;
  settings->threads = args.threads;
  settings->draw.strain_scale = args.strain_scale > 0 ? args.strain_scale : default_strain_scale(config.scene);
  settings->draw.speed_scale = args.speed_scale * 100;  // m/s -> cm/s
  settings->progress = !args.quiet && isatty(STDERR_FILENO);
  settings->encoder_threads = std::thread::hardware_concurrency() > 2 ? 2 : 1;
  settings->vtk_every = args.vtk.every;
  settings->vtk_compress = args.vtk.compress;
}

// What was drawn, in what time; a warning when polygons left a fixed view.
void report_sequence(const RenderArgs& args, const Config& config, const SequenceSettings& settings,
                     const SequenceResult& r) {
  const int frames = std::max(1, r.frames);
  std::printf("%s: %d frames %dx%d (%s) in %s/, one every %d steps; %lld steps, t = %.6g s, stopped by %s\n",
              config.name.c_str(), r.frames, settings.width, settings.height, colour_mode_name(settings.draw.mode),
              settings.out_dir.c_str(), settings.every, static_cast<long long>(r.run.steps), r.run.sim_time_s,
              describe_stop(r.run.stop_reason).c_str());
  if (r.vtk_files > 0)
    std::printf("VTK: %d time%s in %s/fragsim.pvd (files in %s/vtk/)\n", r.vtk_files, r.vtk_files == 1 ? "" : "s",
                settings.out_dir.c_str(), settings.out_dir.c_str());
  std::printf(
      "timing: simulation %.2f s (waited %.2f s for the renderer), drawing %.1f ms/frame, PNG %.1f ms/frame, "
      "total %.2f s [%s]\n",
      r.run.wall_s, r.simulation_blocked_s, 1e3 * r.draw_s / frames, 1e3 * r.encode_s / frames, r.wall_s,
      r.renderer.c_str());
  if (r.first_frame_outside >= 0) {
    // The view is fixed: what left it cannot be kept in it; say where, and the view that holds it.
    const ViewRect& e = r.extent;
    const double mx = 0.03 * (e.x1 - e.x0), my = 0.03 * (e.y1 - e.y0);
    std::fprintf(stderr,
                 "warning: --view %s cannot keep every polygon in the frame: from frame %d (t = %.4g s) polygons "
                 "leave it; --view fit follows them, or --view %s holds every frame\n",
                 args.view.c_str(), r.first_frame_outside, r.first_time_outside,
                 (format_general(e.x0 - mx, 4) + "," + format_general(e.y0 - my, 4) + "," +
                  format_general(e.x1 + mx, 4) + "," + format_general(e.y1 + my, 4))
                     .c_str());
  }
}

// frames.mp4 from the PNG frames by ffmpeg (libx264); the exit status.
int make_video(const std::string& ffmpeg, const std::string& out_dir, double rate) {
  const std::string pattern = out_dir + "/frame_%06d.png", video = out_dir + "/frames.mp4";
  const int status =
      run_program({ffmpeg, "-y", "-loglevel", "error", "-framerate", format_exact(rate), "-i", pattern, "-vf",
                   "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-c:v", "libx264", "-pix_fmt", "yuv420p", "-crf", "18", video});
  if (status != 0) {
    std::fprintf(stderr, "error: --mp4: ffmpeg failed (exit status %d); the PNG frames are in %s/\n", status,
                 out_dir.c_str());
    return 1;
  }
  std::printf("video: %s (%g frames/s)\n", video.c_str(), rate);
  return 0;
}

int render_command(const RenderArgs& args) {
  SequenceSettings settings;
  const std::string ffmpeg = check_render_options(args, &settings);
  const std::string path = scene_path_or_list(args.config);
  // The default folder is out/<the file's stem, the scene's name>-frames.
  settings.out_dir = args.out_dir.empty() ? "out/" + fs::path(path).stem().string() + "-frames" : args.out_dir;
  const Config config = load_config_for_run(path, args.sets, settings.out_dir);
  apply_config(args, config, &settings);

  const SequenceResult r = render_sequence(config, settings);
  report_sequence(args, config, settings, r);
  if (!r.run.complete) {
    std::fprintf(stderr,
                 "interrupted: the %d frames drawn are kept and indexed in %s/frames.csv; summary.json says "
                 "\"complete\": false%s\n",
                 r.frames, settings.out_dir.c_str(), args.mp4 ? "; no video made" : "");
    return 130;
  }
  return args.mp4 ? make_video(ffmpeg, settings.out_dir, args.mp4_rate) : 0;
}

}  // namespace

Command add_render(CLI::App& app) {
  struct Args {
    RenderArgs render;
    int every = 0;
    double fps = 0;
  };
  auto args = std::make_shared<Args>();
  RenderArgs& r = args->render;
  CLI::App* render = app.add_subcommand("render", "run a scene and write a numbered PNG frame sequence (offscreen)");
  render->add_option("config", r.config, "scene config file or scene name")->required();
  render->add_option("--set", r.sets, "override a key: section.key=value (repeatable)");
  render->add_option("--out", r.out_dir, "output folder (default: out/<scene name>-frames)")->check(kNonEmptyPath);
  render->add_option("--every", args->every, "a frame every N steps");
  render->add_option("--fps", args->fps, "frames per second of simulated time (5e4: one every 20 us)");
  render->add_option("--size", r.size, "frame size WxH in pixels")->capture_default_str();
  render
      ->add_option("--mode", r.mode,
                   "colouring: auto | ratio | strain | fragments | speed | plain (auto: strain when breaking is off)")
      ->capture_default_str();
  render->add_option("--view", r.view, "initial | fit | X0,Y0,X1,Y1 (cm)")->capture_default_str();
  render->add_option("--strain-scale", r.strain_scale, "|strain| at the colour bar ends (0: t_eps)");
  render->add_option("--speed-scale", r.speed_scale, "m/s at the colour bar top (0: automatic)");
  render->add_option("--mp4-rate", r.mp4_rate, "video frames per second")->capture_default_str();
  render->add_flag("--mp4", r.mp4, "also encode frames.mp4 (needs ffmpeg on the PATH)");
  render->add_flag("--quiet", r.quiet, "no progress bar");
  render
      ->add_option("--threads", r.threads,
                   "threads of the simulation step (default 1: drawing uses the other cores; 0: all cores; "
                   "results are identical for any count)")
      ->check(kThreadCount);
  render->add_flag("--allow-large", r.allow_large,
                   "run even when the solid's memory estimate exceeds the available memory");
  add_vtk_options(render, &r.vtk);
  return {render, [args, render] {
            RenderArgs r = args->render;
            if (render->count("--every")) r.every = args->every;
            if (render->count("--fps")) r.fps = args->fps;
            r.interrupt = &g_interrupt;
            install_signal_handlers();
            return render_command(r);
          }};
}

}  // namespace fragsim::cli
