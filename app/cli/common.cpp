// SPDX-License-Identifier: GPL-3.0-or-later
// What several subcommands share: signal handling, the --out validator, running a config.
#include <atomic>
#include <cerrno>
#include <climits>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/cli/cli.h"
#include "app/lib/assets.h"
#include "app/lib/build_info.h"
#include "app/lib/checkpoint.h"
#include "app/lib/format.h"
#include "app/lib/run.h"
#include "app/lib/vtk_writer.h"

namespace fragsim::cli {

// SIGINT/SIGTERM: the run ends after the current step and writes its outputs, incomplete. A
// second signal is not caught (signal() is async-signal-safe): it ends the process at once.
volatile std::sig_atomic_t g_interrupt = 0;

namespace {

const char kRunSetUpMessage[] = "interrupted while the run was being set up: nothing was written\n";
// What the handler says when it ends the process at once (set before it is installed).
std::atomic<const char*> g_setup_message{kRunSetUpMessage};
static_assert(std::atomic<const char*>::is_always_lock_free, "read in a signal handler");

extern "C" void on_signal(int sig) {
  if (g_run_setting_up.load(std::memory_order_relaxed)) {
    // Building the lattice or estimating stability (or a sweep planning or pooling): nothing
    // polls, and nothing is half-written if the process ends now.
    const char* message = g_setup_message.load(std::memory_order_relaxed);
    [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, message, std::strlen(message));
    _exit(130);
  }
  g_interrupt = 1;
  std::signal(sig, SIG_DFL);
}

// A number of summary.json, or nullopt where it is null or absent.
std::optional<double> json_number(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  return it->get<double>();
}

// beta: the MLE of the power-law tail of the fragments of 2+ polygons (docs/model.md#statistics),
// with its bootstrap error; then the other exponent estimates of summary.json where they are
// defined (beta_large, the large fragments'), each with its error.
void print_beta_lines(const nlohmann::json& f) {
  if (const auto beta = json_number(f, "beta_mle")) {
    const auto err = json_number(f, "beta_mle_err");
    std::printf("beta_mle = %.3f%s (the power-law tail: %lld fragments of 2+ polygons above xmin = %.3g g)\n", *beta,
                err ? (" +- " + format_general(*err, 2) + " (bootstrap)").c_str() : "", f.value("tail", 0LL),
                json_number(f, "xmin").value_or(0));
  } else {
    std::printf("beta_mle: none (too few fragments of 2+ polygons to fit a power law)\n");
  }
  // Each as "beta_X" with "beta_X_err" in summary.json, and where it is defined.
  const std::pair<const char*, const char*> others[] = {
      {"beta_large", "the upper segment of a broken power law: the large fragments, docs/model.md#beta-large"}};
  for (const auto& [other, what] : others)
    if (const auto beta = json_number(f, other)) {
      const auto err = json_number(f, (std::string(other) + "_err").c_str());
      std::printf("%s = %.3f%s (%s)\n", other, *beta, err ? (" +- " + format_general(*err, 2)).c_str() : "", what);
    }
}

// The result a user came for, from the run's summary.json (written last, so it is the run's
// own): fragments, broken beams, the exponent with its error, K and nu (uniaxial). False when
// there is no readable summary.json.
bool print_result_lines(const std::string& out_dir) {
  nlohmann::json s;
  try {
    std::ifstream in(out_dir + "/summary.json");
    if (!in) return false;
    s = nlohmann::json::parse(in);
  } catch (const std::exception&) {
    return false;
  }
  const nlohmann::json f = s.value("fragments", nlohmann::json::object());
  std::printf("fragments: %lld (%lld of one polygon), broken beams: %lld of %lld\n", f.value("count", 0LL),
              f.value("singles", 0LL), s.value("broken_beams", 0LL), s.value("beams", 0LL));
  const auto uniaxial = s.find("uniaxial");
  if (uniaxial == s.end()) print_beta_lines(f);  // a uniaxial run measures moduli, not fragments
  if (uniaxial != s.end() && uniaxial->is_object()) {
    const nlohmann::json& u = *uniaxial;
    const auto K = json_number(u, "K_dyn_per_cm2");
    const auto nu = json_number(u, "nu");
    if (K && nu)
      std::printf("uniaxial %s: K = %.4g dyn/cm^2 (r^2 = %.4f), nu = %.4f\n", u.value("mode", "").c_str(), *K,
                  json_number(u, "K_r2").value_or(0), *nu);
    else
      std::printf("uniaxial: K and nu not measured (the run ended before the layers' ramp was over)\n");
  }
  return true;
}

void print_run(const Config& config, const RunResult& r, const std::string& out_dir, int vtk_files) {
  std::printf("%s: %lld steps, t = %.6g s, %.2f s wall, stopped by %s\n", config.name.c_str(),
              static_cast<long long>(r.steps), r.sim_time_s, r.wall_s, describe_stop(r.stop_reason).c_str());
  if (r.wave) {
    if (r.wave->valid)
      std::printf("wave: compression front reaches the boundary (r = %.2f cm) at %.4g s, front speed %.1f m/s\n",
                  r.wave->boundary_radius, r.wave->front_arrival_s, r.wave->front_speed / 100);
    else
      std::printf("wave: the compression front did not reach the boundary before the run ended\n");
  }
  print_result_lines(out_dir);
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
  print_t_max_note(config, r);
}

}  // namespace

void print_t_max_note(const Config& config, const RunResult& r) {
  const PhysicsDef& p = config.scene.physics;
  if (r.complete && r.stop_reason == StopReason::kTMax && p.breaking_enabled && p.contacts_enabled &&
      p.contact_law == ContactLaw::kPaper)
    std::printf(
        "note: the run ended at run.t_max, not by the stop rule: under the paper's contact law beams keep breaking "
        "and the fragments depend on run.t_max (docs/model.md#contact-law)\n");
}

void add_output_options(CLI::App* app, OutputArgs* args) {
  auto* quiet = app->add_flag("--quiet", args->quiet, "print nothing but errors");
  app->add_flag("--summary", args->summary, "no progress, only the result lines at the end")->excludes(quiet);
}

Verbosity OutputArgs::verbosity() const {
  return quiet ? Verbosity::kQuiet : summary ? Verbosity::kSummary : Verbosity::kProgress;
}

void install_signal_handlers(const char* setup_message) {
  g_setup_message.store(setup_message ? setup_message : kRunSetUpMessage, std::memory_order_relaxed);
  g_run_setting_up.store(true, std::memory_order_relaxed);
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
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

int run_config(const Config& config, const std::string& out_dir, Verbosity verbosity, int threads,
               double checkpoint_every, const Checkpoint* resume, bool allow_large, const VtkArgs& vtk) {
  RunOptions options;
  options.out_dir = out_dir;
  // On a terminal a bar redrawn in place; in a log, a line at each tenth of run.t_max.
  options.progress = verbosity == Verbosity::kProgress && isatty(STDERR_FILENO);
  options.progress_lines = verbosity == Verbosity::kProgress && !options.progress;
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
  if (verbosity != Verbosity::kQuiet) print_run(config, r, out_dir, series ? series->written() : 0);
  return r.complete ? 0 : 130;
}

}  // namespace fragsim::cli
