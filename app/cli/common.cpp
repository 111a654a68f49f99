// SPDX-License-Identifier: GPL-3.0-or-later
// What several subcommands share: signal handling, the --out validator, running a config.
#include <cerrno>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <unistd.h>

#include "app/cli/cli.h"
#include "app/lib/assets.h"
#include "app/lib/build_info.h"
#include "app/lib/checkpoint.h"
#include "app/lib/run.h"
#include "app/lib/vtk_writer.h"

namespace fragsim::cli {

// SIGINT/SIGTERM: the run ends after the current step and writes its outputs, incomplete. A
// second signal is not caught (signal() is async-signal-safe): it ends the process at once.
volatile std::sig_atomic_t g_interrupt = 0;

namespace {

extern "C" void on_signal(int sig) {
  if (g_run_setting_up.load(std::memory_order_relaxed)) {
    // Building the lattice or estimating stability: nothing polls, nothing is written yet.
    static const char message[] = "interrupted while the run was being set up: nothing was written\n";
    [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, message, sizeof message - 1);
    _exit(130);
  }
  g_interrupt = 1;
  std::signal(sig, SIG_DFL);
}

void print_run(const std::string& name, const RunResult& r, const std::string& out_dir, int vtk_files) {
  std::printf("%s: %lld steps, t = %.6g s, %.2f s wall, stopped by %s\n", name.c_str(), static_cast<long long>(r.steps),
              r.sim_time_s, r.wall_s, describe_stop(r.stop_reason).c_str());
  if (r.wave) {
    if (r.wave->valid)
      std::printf("wave: compression front reaches the boundary (r = %.2f cm) at %.4g s, front speed %.1f m/s\n",
                  r.wave->boundary_radius, r.wave->front_arrival_s, r.wave->front_speed / 100);
    else
      std::printf("wave: the compression front did not reach the boundary before the run ended\n");
  }
  std::printf(
      "outputs in %s/ (summary.json, series.csv, breaks.csv, fragments.csv, histogram.csv, broken_fraction.csv, "
      "beams.csv, polygons.csv, fragments_series.csv, %sconfig.toml)\n",
      out_dir.c_str(), std::filesystem::exists(out_dir + "/damage.csv") ? "damage.csv, " : "");
  if (vtk_files > 0)
    std::printf("VTK: %d time%s in %s/fragsim.pvd (open it in ParaView; files in %s/vtk/)\n", vtk_files,
                vtk_files == 1 ? "" : "s", out_dir.c_str(), out_dir.c_str());
  if (!r.complete)
    std::printf("interrupted: the outputs are marked \"complete\": false; continue with: fragsim resume %s\n",
                out_dir.c_str());
}

}  // namespace

void install_signal_handlers() {
  g_run_setting_up.store(true, std::memory_order_relaxed);
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::string scene_path_or_list(const std::string& name_or_path) {
  const bool is_path = name_or_path.find('/') != std::string::npos || name_or_path.find(".toml") != std::string::npos;
  const std::vector<AssetDir> dirs = asset_dirs();
  if (is_path || !find_asset(AssetKind::kScene, name_or_path, dirs).empty()) return resolve_scene_path(name_or_path);
  std::string names;
  for (const AssetEntry& e : list_assets(AssetKind::kScene, dirs)) names += (names.empty() ? "" : ", ") + e.name;
  if (names.empty()) return resolve_scene_path(name_or_path);  // no scenes anywhere: "cannot open" names the folder
  throw ConfigError("no scene named '" + name_or_path + "'; the scenes are " + names +
                    " (a config file needs a / or .toml in its name)");
}

std::vector<Command> add_commands(CLI::App& app) {
  app.set_version_flag("--version", build_identity("fragsim"));
  app.require_subcommand(1);
  return {add_run(app),    add_resume(app),  add_sweep(app),          add_reproduce(app), add_elastic(app),
          add_render(app), add_figures(app), add_check_contacts(app), add_keys(app),      add_scenes(app)};
}

const CLI::Validator kNonEmptyPath(
    [](std::string& s) { return s.empty() ? std::string("expected a path, not an empty string") : std::string(); },
    "PATH");

const CLI::Validator kPositiveSeconds(
    [](std::string& s) {
      char* end = nullptr;
      const double v = std::strtod(s.c_str(), &end);
      return end != s.c_str() && *end == 0 && v > 0 && std::isfinite(v)
                 ? std::string()
                 : "expected a time in seconds > 0, not '" + s + "'";
    },
    "SECONDS");

const CLI::Validator kThreadCount(
    [](std::string& s) {
      char* end = nullptr;
      const long v = std::strtol(s.c_str(), &end, 10);
      return end != s.c_str() && *end == 0 && v >= 0 && v <= 4096
                 ? std::string()
                 : "expected 0 (all cores) or a number of threads up to 4096, not '" + s + "'";
    },
    "N");

const CLI::Validator kSeedCount(
    [](std::string& s) {
      char* end = nullptr;
      const long v = std::strtol(s.c_str(), &end, 10);
      return end != s.c_str() && *end == 0 && v >= 1 && v <= 1000000
                 ? std::string()
                 : "expected a number of seeds from 1 to 1000000, not '" + s + "'";
    },
    "N");

const CLI::Validator kPositiveSteps(
    [](std::string& s) {
      char* end = nullptr;
      errno = 0;
      const long long v = std::strtoll(s.c_str(), &end, 10);
      if (s.empty() || *end != '\0' || errno != 0 || v < 1 || v > INT_MAX)
        return "expected a whole number of steps, 1 or more, not '" + s + "'";
      return std::string();
    },
    "N");

void add_vtk_options(CLI::App* app, VtkArgs* args) {
  app->add_option("--vtk-every", args->every,
                  "write the state as VTK (ParaView) every N steps, and the last: DIR/fragsim.pvd, DIR/vtk/")
      ->check(kPositiveSteps);
  app->add_flag("--vtk-compress", args->compress, "zlib-compress the VTK files' arrays");
}

int run_config(const Config& config, const std::string& out_dir, bool quiet, int threads, double checkpoint_every,
               const Checkpoint* resume, bool allow_large, const VtkArgs& vtk) {
  RunOptions options;
  options.out_dir = out_dir;
  options.progress = !quiet && isatty(STDERR_FILENO);
  options.threads = threads;
  options.checkpoint_every = checkpoint_every;
  options.interrupt = &g_interrupt;
  options.allow_large = allow_large;
  install_signal_handlers();
  std::unique_ptr<VtkSeries> series;
  SnapshotFanOut fan;
  if (vtk.every > 0) {
    series = std::make_unique<VtkSeries>(out_dir, VtkProvenance{config_hash(config), config.name}, vtk.compress);
    fan.add(vtk.every, [&series](const std::shared_ptr<const Snapshot>& s) { series->write(*s); });
  }
  const RunHooks hooks = fan.hooks([&] {
    if (series)
      series->start();
    else if (!resume)
      remove_vtk_output(out_dir);
  });
  const RunResult r = run_headless(config, options, hooks, resume);
  fan.finish();  // nothing left: the one consumer takes every call
  print_run(config.name, r, out_dir, series ? series->written() : 0);
  return r.complete ? 0 : 130;
}

}  // namespace fragsim::cli
