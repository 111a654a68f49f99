// fragsim: the command-line tool. Subcommands: run, resume, sweep, reproduce, elastic, render, figures, check-contacts, keys.
#include <csignal>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "app/build_info.h"
#include "app/check_contacts.h"
#include "app/checkpoint.h"
#include "app/config.h"
#include "app/elastic.h"
#include "app/mpi_dispatch.h"
#include "app/output.h"
#include "app/render_command.h"
#include "app/run.h"
#include "app/sweep.h"

namespace {

// SIGINT/SIGTERM: the run ends after the current step and writes its outputs, incomplete. A
// second signal is not caught (signal() is async-signal-safe): it ends the process at once.
volatile std::sig_atomic_t g_interrupt = 0;
extern "C" void on_signal(int sig) {
  g_interrupt = 1;
  std::signal(sig, SIG_DFL);
}

void install_signal_handlers() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

void print_run(const std::string& name, const fragsim::RunResult& r, const std::string& out_dir) {
  std::printf("%s: %lld steps, t = %.6g s, %.2f s wall, stopped by %s\n", name.c_str(), static_cast<long long>(r.steps),
              r.sim_time_s, r.wall_s, fragsim::describe_stop(r.stop_reason).c_str());
  if (r.wave_measured) {
    if (r.wave.valid)
      std::printf("wave: compression front reaches the boundary (r = %.2f cm) at %.4g s, front speed %.1f m/s\n",
                  r.wave.boundary_radius, r.wave.front_arrival_s, r.wave.front_speed / 100);
    else
      std::printf("wave: the compression front did not reach the boundary before the run ended\n");
  }
  std::printf("outputs in %s/ (summary.json, series.csv, breaks.csv, fragments.csv, histogram.csv, broken_fraction.csv, "
              "beams.csv, config.toml)\n", out_dir.c_str());
  if (!r.complete)
    std::printf("interrupted: the outputs are marked \"complete\": false; continue with: fragsim resume %s\n",
                out_dir.c_str());
}

// Runs a config (from the start, or from a checkpoint) with the CLI's options and signal
// handling; exit code 0, or 130 when interrupted.
int run_config(const fragsim::Config& config, const std::string& out_dir, bool quiet, int threads,
               double checkpoint_every, const fragsim::Checkpoint* resume) {
  using namespace fragsim;
  RunOptions options;
  options.out_dir = out_dir;
  options.progress = !quiet && isatty(STDERR_FILENO);
  options.threads = threads;
  options.checkpoint_every = checkpoint_every;
  options.interrupt = &g_interrupt;
  install_signal_handlers();
  const RunResult r = run_headless(config, options, {}, resume);
  print_run(config.scene.name, r, out_dir);
  return r.complete ? 0 : 130;
}

int resume_command(const std::string& dir, int threads, double checkpoint_every, bool quiet) {
  using namespace fragsim;
  const std::string path = dir + "/" + kCheckpointFile;
  const Checkpoint checkpoint = read_checkpoint(path);
  Config config = parse_config(checkpoint.config_toml, path);
  config.scene.name = checkpoint.scene_name;
  return run_config(config, dir, quiet, threads, checkpoint_every, &checkpoint);
}

int run_command(const std::string& config_name, const std::vector<std::string>& sets, std::string out_dir,
                bool quiet, int threads, double checkpoint_every) {
  using namespace fragsim;
  const std::string path = resolve_scene_path(config_name);
  // The default folder is out/<the file's stem>, the scene's name.
  if (out_dir.empty()) out_dir = "out/" + std::filesystem::path(path).stem().string();
  const Config config = load_config_for_run(path, sets, out_dir);
  return run_config(config, out_dir, quiet, threads, checkpoint_every, nullptr);
}

int sweep_command(const std::string& name, fragsim::SweepOptions options) {
  using namespace fragsim;
  std::string path = name;
  if (name.find('/') == std::string::npos && name.find(".toml") == std::string::npos)
    path = std::string(FRAGSIM_ASSETS_DIR) + "/sweeps/" + name + ".toml";
  const SweepDef def = load_sweep(path);
  if (options.out_dir.empty()) options.out_dir = "out/sweep-" + def.title;
  const int failed = run_sweep(def, options);
  return failed ? 1 : 0;
}

void print_keys() {
  std::printf("| key | type | unit | default | meaning |\n|---|---|---|---|---|\n");
  for (const auto& k : fragsim::config_keys())
    std::printf("| `%s` | %s | %s | `%s` | %s |\n", k.name.c_str(), k.type.c_str(), k.unit.c_str(),
                k.default_value.c_str(), k.description.c_str());
}

}  // namespace

// --out "" would fall back to the default folder without a word.
const CLI::Validator kNonEmptyPath(
    [](std::string& s) { return s.empty() ? std::string("expected a path, not an empty string") : std::string(); },
    "PATH");

int main(int argc, char** argv) {
  const fragsim::MpiSession mpi(&argc, &argv);  // only under mpirun
  CLI::App app{"fragsim: fragmentation of brittle solids, the discrete element model of Kun & Herrmann (1996)"};
  app.set_version_flag("--version", fragsim::build_identity("fragsim"));
  app.require_subcommand(1);

  std::string config_name, out_dir;
  std::vector<std::string> sets;
  bool quiet = false;
  int threads = 0;
  CLI::App* run = app.add_subcommand("run", "run a scene headless and write its outputs");
  run->add_option("config", config_name, "scene config file, or a scene name from assets/scenes (explosion, impact, uniaxial)")
      ->required();
  run->add_option("--set", sets, "override a key: section.key=value (repeatable)");
  run->add_option("--out", out_dir, "output folder (default: out/<scene name>)")->check(kNonEmptyPath);
  run->add_flag("--quiet", quiet, "no progress bar");
  double checkpoint_every = 0;
  run->add_option("--checkpoint-every", checkpoint_every, "write DIR/checkpoint.bin every T s of simulated time");
  run->add_option("--threads", threads, "threads of the step (default 0: all cores; results are identical for any count)");

  std::string resume_dir;
  CLI::App* resume = app.add_subcommand("resume", "continue a run from DIR/checkpoint.bin (bit-identical to an uninterrupted run)");
  resume->add_option("dir", resume_dir, "the run's output folder")->required();
  resume->add_option("--threads", threads, "threads of the step (default 0: all cores)");
  resume->add_option("--checkpoint-every", checkpoint_every, "keep writing checkpoints every T s of simulated time");
  resume->add_flag("--quiet", quiet, "no progress bar");

  std::string sweep_file;
  fragsim::SweepOptions sweep_options;
  CLI::App* sweep = app.add_subcommand("sweep", "run a parameter sweep over seeds in parallel, pool and fit the fragments");
  sweep->add_option("sweep", sweep_file, "sweep file, or a name from assets/sweeps (table2, paper, potential, tmax)")->required();
  sweep->add_option("--out", sweep_options.out_dir, "output folder (default: out/sweep-<title>)")->check(kNonEmptyPath);
  sweep->add_option("--seeds", sweep_options.seeds, "seeds per point (overrides the file)");
  sweep->add_option("--threads", sweep_options.threads, "parallel runs (default: all cores)");
  sweep->add_option("--set", sweep_options.sets, "override a key in every run: section.key=value (repeatable)");
  sweep->add_option("--only-seed", sweep_options.only_seed, "run only this seed's runs (one task of a job array)");
  sweep->add_flag("--merge", sweep_options.merge, "run nothing: pool the finished runs and write the report");
  bool sweep_quiet = false;
  sweep->add_flag("--quiet", sweep_quiet, "no per-run progress lines");

  fragsim::ReproduceOptions reproduce_options;
  CLI::App* reproduce =
      app.add_subcommand("reproduce", "run the table2, paper, potential and tmax sweeps and write docs/reproduction.md");
  reproduce->add_option("--out", reproduce_options.out_dir, "sweep outputs")->capture_default_str()->check(kNonEmptyPath);
  reproduce->add_option("--doc", reproduce_options.doc, "the report to write")->capture_default_str()->check(kNonEmptyPath);
  reproduce->add_option("--seeds", reproduce_options.seeds, "seeds per point (default: the sweep files', 8)");
  reproduce->add_option("--threads", reproduce_options.threads, "parallel runs (default: all cores)");
  reproduce->add_option("--set", reproduce_options.sets,
                        "override a key in every run of every sweep: section.key=value (repeatable; not a key a sweep varies)");

  fragsim::ElasticArgs elastic_args;
  CLI::App* elastic = app.add_subcommand("elastic", "elastic moduli K and nu against E by uniaxial loading (paper Figs. 3-5)");
  elastic->add_option("--out", elastic_args.out_dir, "output folder (default: out/elastic)")->check(kNonEmptyPath);
  elastic->add_option("--set", elastic_args.sets, "override a key in every run: section.key=value (repeatable)");
  elastic->add_flag("--quiet", elastic_args.quiet, "no per-run lines");

  fragsim::RenderArgs render_args;
  CLI::App* render = app.add_subcommand("render", "run a scene and write a numbered PNG frame sequence (offscreen)");
  render->add_option("config", render_args.config, "scene config file or scene name")->required();
  render->add_option("--set", render_args.sets, "override a key: section.key=value (repeatable)");
  render->add_option("--out", render_args.out_dir, "output folder (default: out/<scene name>-frames)")->check(kNonEmptyPath);
  int render_every = 0;
  double render_fps = 0;
  render->add_option("--every", render_every, "a frame every N steps");
  render->add_option("--fps", render_fps, "frames per second of simulated time (5e4: one every 20 us)");
  render->add_option("--size", render_args.size, "frame size WxH in pixels")->capture_default_str();
  render->add_option("--mode", render_args.mode,
                     "colouring: auto | ratio | strain | fragments | speed | plain (auto: strain when breaking is off)")
      ->capture_default_str();
  render->add_option("--view", render_args.view, "initial | fit | X0,Y0,X1,Y1 (cm)")->capture_default_str();
  render->add_option("--strain-scale", render_args.strain_scale, "|strain| at the colour bar ends (0: t_eps)");
  render->add_option("--speed-scale", render_args.speed_scale, "m/s at the colour bar top (0: automatic)");
  render->add_option("--mp4-rate", render_args.mp4_rate, "video frames per second")->capture_default_str();
  render->add_flag("--mp4", render_args.mp4, "also encode frames.mp4 (needs ffmpeg on the PATH)");
  render->add_flag("--quiet", render_args.quiet, "no progress bar");

  fragsim::FiguresArgs figures_args;
  CLI::App* figures = app.add_subcommand("figures", "render the paper's figures (Figs. 6, 7, 8, 15) and plots");
  figures->add_option("--out", figures_args.out_dir, "output folder (default: out/figures)")->check(kNonEmptyPath);
  figures->add_option("--size", figures_args.size, "frame size WxH in pixels")->capture_default_str();
  figures->add_flag("--quiet", figures_args.quiet, "no progress bar");

  fragsim::CheckContactsArgs check_args;
  CLI::App* check = app.add_subcommand("check-contacts", "cross-check the overlap contacts against Box2D 2.4.1");
  check->add_option("--pairs", check_args.pairs, "random convex pairs")->capture_default_str();
  check->add_option("--seed", check_args.seed, "random seed")->capture_default_str();
  check->add_flag("--verbose", check_args.verbose, "print the worst cases in full");

  app.add_subcommand("keys", "list every config key with its unit and default (markdown)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version print and exit 0; a bad command line is bad input, exit 2 like a
    // bad config, with the same "error:" prefix.
    if (e.get_exit_code() == 0) return app.exit(e);
    std::fprintf(stderr, "error: %s (fragsim --help lists the commands and options)\n", e.what());
    return 2;
  }
  try {
    if (app.got_subcommand("run")) return run_command(config_name, sets, out_dir, quiet, threads, checkpoint_every);
    if (app.got_subcommand("resume")) return resume_command(resume_dir, threads, checkpoint_every, quiet);
    if (app.got_subcommand("sweep")) {
      sweep_options.progress = !sweep_quiet;
      return sweep_command(sweep_file, sweep_options);
    }
    if (app.got_subcommand("reproduce")) {
      reproduce_options.progress = !sweep_quiet;
      return fragsim::run_reproduction(reproduce_options) ? 1 : 0;
    }
    if (app.got_subcommand("elastic")) return fragsim::elastic_command(elastic_args);
    if (app.got_subcommand("render")) {
      if (render->count("--every")) render_args.every = render_every;
      if (render->count("--fps")) render_args.fps = render_fps;
      render_args.interrupt = &g_interrupt;
      install_signal_handlers();
      return fragsim::render_command(render_args);
    }
    if (app.got_subcommand("figures")) return fragsim::figures_command(figures_args);
    if (app.got_subcommand("check-contacts")) return fragsim::check_contacts_command(check_args);
    if (app.got_subcommand("keys")) {
      print_keys();
      return 0;
    }
  } catch (const fragsim::ConfigError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {  // a bad option value (fragsim render, figures)
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
