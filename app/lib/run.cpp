// SPDX-License-Identifier: GPL-3.0-or-later
// Sections: stop reasons and the stop rule | the gate (stability) | the blow-up guard |
// the loop | run_headless.
#include "app/lib/run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <sstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/lib/build_info.h"
#include "app/lib/checkpoint.h"
#include "app/lib/output.h"
#include "app/lib/resources.h"
#include "app/lib/run_outputs.h"
#include "app/lib/run_record.h"
#include "app/lib/run_rules.h"
#include "sim/fragments.h"

namespace fragsim {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_run_setting_up{false};

// ---------------------------------------------------------------- stop reasons and the stop rule

const char* stop_reason_name(StopReason reason) {
  switch (reason) {
    case StopReason::kQuietSteps:
      return "quiet_steps";
    case StopReason::kTMax:
      return "t_max";
    case StopReason::kInterrupted:
      return "interrupted";
  }
  return "t_max";
}

std::string describe_stop(StopReason reason) {
  switch (reason) {
    case StopReason::kQuietSteps:
      return "the stop rule: no break for run.quiet_time (or run.quiet_steps steps)";
    case StopReason::kTMax:
      return "run.t_max";
    case StopReason::kInterrupted:
      return "an interrupt";
  }
  return "run.t_max";
}

int64_t quiet_steps_for(const RunDef& run, double dt) {
  if (run.quiet_steps > 0) return run.quiet_steps;
  const double steps = run.quiet_time / dt;
  // Beyond any run's length (load_config caps run.t_max at 1e15 steps): the rule never fires.
  if (!(steps < 1e15)) return std::numeric_limits<int64_t>::max();
  const double nearest = std::round(steps);
  if (std::abs(steps - nearest) <= 1e-9 * std::max(1.0, steps)) return std::max<int64_t>(1, std::llround(nearest));
  return std::max<int64_t>(1, static_cast<int64_t>(std::ceil(steps)));
}

StopRule::StopRule(const RunDef& run, const SceneDef& scene)
    : quiet_steps_(quiet_steps_for(run, scene.physics.dt)),
      max_steps_(static_cast<int64_t>(std::ceil(run.t_max / scene.physics.dt - 1e-9))),
      breaking_enabled_(scene.physics.breaking_enabled) {}

std::optional<StopReason> StopRule::after_step(const World& world) {
  if (!world.last_breaks().empty()) {
    any_break_ = true;
    quiet_ = 0;
  } else if (++quiet_ >= quiet_steps_ && any_break_ && breaking_enabled_) {
    return StopReason::kQuietSteps;
  }
  if (world.state().step >= max_steps_) return StopReason::kTMax;
  return std::nullopt;
}

// ---------------------------------------------------------------- the gate

void check_stability(const World& world, const std::string& source) { check_stability(world.stability(), source); }

namespace {

// The largest time step, rounded down to 3 significant digits, at which the upper bound of
// omega*dt (which scales with dt) is within the Gear limit: no refusal and no warning.
double suggested_dt(const Stability& s) {
  const double dt = kGearStableOmegaDt * s.dt / s.upper_omega_dt();
  const double unit = std::pow(10.0, std::floor(std::log10(dt)) - 2);
  return std::floor(dt / unit) * unit;
}

}  // namespace

void check_stability(const Stability& s, const std::string& source) {
  if (!std::isfinite(s.lower_omega_dt()) || !std::isfinite(s.upper_omega_dt())) {
    std::ostringstream m;
    m << source << ": the stability estimate omega*dt is not a finite number (" << s.lower_omega_dt()
      << "): material.E, material.Y or material.density is too extreme for double precision";
    throw StabilityError(m.str());
  }
  if (s.lower_omega_dt() > kGearStableOmegaDt) {
    std::ostringstream m;
    m << source << ": run.dt = " << s.dt
      << " s is unstable: the stiffest beam or contact has omega*dt = " << s.lower_omega_dt()
      << " (at least), and the Gear integrator diverges above " << kGearStableOmegaDt;
    const double suggestion = suggested_dt(s);
    if (std::isfinite(suggestion) && suggestion > 0)
      m << "; use run.dt <= " << suggestion << " s (where even the upper bound of omega*dt is within "
        << kGearStableOmegaDt << ")";
    throw StabilityError(m.str());
  }
}

Config load_config_for_run(const std::string& path, const std::vector<std::string>& sets, const std::string& out_dir) {
  try {
    return load_config(path, sets);
  } catch (...) {
    std::error_code ec;
    if (std::filesystem::is_directory(out_dir, ec)) remove_output(out_dir, "summary.json");
    throw;
  }
}

namespace {

// A run that passed the gate: its folder is ready and its time step within the Gear limit.
struct AcceptedRun {
  Scene scene;
  Stability stability;  // one 6x6 eigenproblem per beam: computed once (seconds at 10^6 polygons)
  double build_s = 0;   // s
};

AcceptedRun open_gate(const Config& config, const RunOptions& options) {
  std::error_code ec;
  const bool folder_existed = std::filesystem::exists(options.out_dir, ec);
  try {
    check_memory(config, 1, options.allow_large);
  } catch (const ConfigError&) {
    if (folder_existed) remove_output(options.out_dir, "summary.json");
    throw;
  }
  prepare_output_dir(options.out_dir);
  remove_output(options.out_dir, "summary.json");
  const auto build_start = Clock::now();
  AcceptedRun run;
  try {
    run.scene = build_scene(config.scene, options.threads);
  } catch (const std::invalid_argument& e) {  // an impossible solid, or a value that overflows
    if (!folder_existed) std::filesystem::remove(options.out_dir, ec);  // only if empty
    throw ConfigError(config.source + ": " + e.what());
  }
  run.build_s = std::chrono::duration<double>(Clock::now() - build_start).count();
  run.stability = run.scene.world->stability();
  if (!options.allow_unstable_dt) {
    try {
      check_stability(run.stability, config.source);
    } catch (const StabilityError&) {
      // Refused before anything was written: a folder made for the run is removed again.
      if (!folder_existed) std::filesystem::remove(options.out_dir, ec);  // only if empty
      throw;
    }
  }
  if (run.stability.upper_omega_dt() > kGearStableOmegaDt)
    std::fprintf(stderr, "warning: omega*dt may reach %.3g (bound), above the Gear limit %.2g\n",
                 run.stability.upper_omega_dt(), kGearStableOmegaDt);
  return run;
}

// ---------------------------------------------------------------- the blow-up guard

// The rules of app/lib/run_rules.h: a non-finite state, or kinetic + elastic energy above 10x
// what was put in. On a blow-up it writes
// the last good state as a checkpoint and a summary.json that says what happened, and throws.
class BlowUpGuard {
 public:
  BlowUpGuard(const Config& config, const RunOptions& options, const Scene& scene, const RunRecorder& recorder,
              const StopRule& stop)
      : config_(config),
        options_(options),
        scene_(scene),
        recorder_(recorder),
        stop_(stop),
        energy_limit_(blow_up_energy_limit(scene, config.scene.kind == SceneKind::kUniaxial)) {
    remember();
  }

  // The current state is good: kept (at every series row) for the checkpoint a blow-up leaves.
  void remember() {
    const World& world = *scene_.world;
    good_.state = world.state();
    good_.counters = world.counters();
    good_.marks = recorder_.marks();
    good_.quiet = stop_.quiet(), good_.any_break = stop_.any_break();
  }

  void check_finite(const World& world) const {
    if (const std::string what = non_finite_state(world); !what.empty()) fail(what);
  }

  void check_energy(const World& world, const Energies& e) const {
    if (const std::string what = energy_blow_up(world, e, energy_limit_, scene_.input_energy); !what.empty())
      fail(what);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    Checkpoint c;
    c.config_toml = resolved_config_toml(config_);
    c.scene_name = config_.name;
    c.state = good_.state;
    c.counters = good_.counters;
    c.quiet = good_.quiet;
    c.any_break = good_.any_break;
    recorder_.fill(&c, good_.marks);
    write_checkpoint(options_.out_dir, c);
    const State& now = scene_.world->state();
    std::ostringstream m;
    m << config_.source << ": the run blew up at step " << now.step << " (t = " << now.time << " s): " << what
      << "; the last good state (step " << good_.state.step << ") is in " << options_.out_dir << "/" << kCheckpointFile
      << " (try a smaller run.dt)";
    nlohmann::ordered_json failed;
    failed["complete"] = false;
    failed["error"] = m.str();
    failed["fragsim_version"] = FRAGSIM_VERSION;
    failed["fragsim_commit"] = build_commit();
    write_file_atomic(options_.out_dir, "summary.json", failed.dump(2) + "\n");
    throw BlowUpError(m.str());
  }

  const Config& config_;
  const RunOptions& options_;
  const Scene& scene_;
  const RunRecorder& recorder_;
  const StopRule& stop_;
  double energy_limit_;  // erg
  struct {
    State state;
    World::Counters counters;
    RunRecorder::Marks marks;
    int64_t quiet = 0;
    bool any_break = false;
  } good_;
};

// ---------------------------------------------------------------- the loop

// The progress report: on a terminal (RunOptions::progress) a bar redrawn in place every 0.2 s
// of wall time; otherwise (RunOptions::progress_lines) one line at each tenth of run.t_max, so a
// log shows the run moving. Both give the broken beams and the fragments so far; the fragments
// are labelled here only (O(polygons + beams), about 1 ms at 10^5 polygons), never per step.
class Progress {
 public:
  Progress(const RunOptions& options, const StopRule& stop, Clock::time_point start)
      : bar_(options.progress),
        lines_(!options.progress && options.progress_lines),
        stop_(stop),
        start_(start),
        last_print_(start) {}

  // Called after each step; does nothing most of the time.
  void after_step(const World& world) {
    if (!bar_ && !lines_) return;
    const int64_t step = world.state().step;
    const double fraction = static_cast<double>(step) / static_cast<double>(stop_.max_steps());
    if (bar_) {
      if ((step & 63) != 0) return;
      const auto now = Clock::now();
      if (std::chrono::duration<double>(now - last_print_).count() <= 0.2) return;
      last_print_ = now;
      print(world, fraction, now);
    } else if (fraction * 10 >= next_tenth_) {
      while (fraction * 10 >= next_tenth_) ++next_tenth_;
      print(world, fraction, Clock::now());
    }
  }

  // After the last step: the bar's final state and its line end (the lines need no more).
  void finish(const World& world) {
    if (!bar_) return;
    print(world, 1.0, Clock::now());
    std::fprintf(stderr, "\n");
  }

 private:
  void print(const World& world, double fraction, Clock::time_point now) const {
    const Model& model = world.model();
    std::vector<int> label;
    const int fragments =
        label_fragments(model.polygon_count, model.beam_i, model.beam_j, world.state().beam_intact, &label);
    const int broken = model.beam_count - world.intact_beam_count();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    if (bar_) {
      const int width = 30;
      const int filled = static_cast<int>(std::min(1.0, fraction) * width);
      std::fprintf(stderr, "\r[%-*.*s] %5.1f%%  t = %.3e s  %d broken beams, %d fragments  elapsed %.1f s  ETA %.1f s ",
                   width, filled, "##############################", 100 * fraction, world.state().time, broken,
                   fragments, elapsed, eta);
    } else {
      std::fprintf(stderr,
                   "progress: %3.0f%% of run.t_max, t = %.3e s, %d broken beams, %d fragments, %.1f s elapsed\n",
                   100 * fraction, world.state().time, broken, fragments, elapsed);
    }
    std::fflush(stderr);
  }

  bool bar_, lines_;
  const StopRule& stop_;
  Clock::time_point start_, last_print_;
  int next_tenth_ = 1;  // the next tenth of run.t_max that prints a line
};

Checkpoint checkpoint_now(const Config& config, const World& world, const RunRecorder& recorder, const StopRule& stop) {
  Checkpoint c;
  c.config_toml = resolved_config_toml(config);
  c.scene_name = config.name;
  c.state = world.state();
  c.counters = world.counters();
  c.quiet = stop.quiet();
  c.any_break = stop.any_break();
  recorder.fill(&c, recorder.marks());
  return c;
}

// Steps until the stop rule, run.t_max or an interrupt; the caller has recorded step 0.
RunResult step_loop(const Config& config, const RunOptions& options, const RunHooks& hooks, World& world,
                    RunRecorder& recorder, StopRule& stop, BlowUpGuard& guard) {
  RunResult result;
  const bool frames = hooks.every > 0 && hooks.on_frame;
  const int64_t checkpoint_steps =
      options.checkpoint_every > 0
          ? std::max<int64_t>(1, std::llround(options.checkpoint_every / config.scene.physics.dt))
          : 0;
  const auto start = Clock::now();
  Progress progress(options, stop, start);
  while (world.state().step < stop.max_steps()) {
    world.step();
    const int64_t step = world.state().step;
    guard.check_finite(world);
    if (const auto energies = recorder.after_step(world)) guard.check_energy(world, *energies);
    if (frames && step % hooks.every == 0) hooks.on_frame(world);
    if (stop.after_step(world) == StopReason::kQuietSteps) {
      result.stop_reason = StopReason::kQuietSteps;
      break;
    }
    if (step % config.run.series_every == 0) guard.remember();
    if (checkpoint_steps && step % checkpoint_steps == 0)
      write_checkpoint(options.out_dir, checkpoint_now(config, world, recorder, stop));
    if (options.interrupt && *options.interrupt) {
      result.stop_reason = StopReason::kInterrupted;
      result.complete = false;
      break;
    }
    progress.after_step(world);
  }
  // An interrupted run can be resumed from here (before the final rows are added).
  if (!result.complete) write_checkpoint(options.out_dir, checkpoint_now(config, world, recorder, stop));
  recorder.finish(world);
  if (frames && world.state().step % hooks.every != 0) hooks.on_frame(world);
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.steps = world.state().step;
  result.sim_time_s = world.state().time;
  progress.finish(world);
  return result;
}

}  // namespace

// ---------------------------------------------------------------- run_headless

RunResult run_headless(const Config& config, const RunOptions& options, const RunHooks& hooks,
                       const Checkpoint* resume) {
  AcceptedRun run = open_gate(config, options);
  g_run_setting_up.store(false, std::memory_order_relaxed);
  if (hooks.on_start) hooks.on_start();
  World& world = *run.scene.world;
  RunRecorder recorder(config, run.scene);
  StopRule stop(config.run, config.scene);
  if (resume) {
    world.restore(resume->state, resume->counters);
    recorder.restore(*resume);
    stop.restore(resume->quiet, resume->any_break);
  } else {
    recorder.start(world);
    if (hooks.every > 0 && hooks.on_frame) hooks.on_frame(world);
  }
  BlowUpGuard guard(config, options, run.scene, recorder, stop);
  RunResult result = step_loop(config, options, hooks, world, recorder, stop, guard);
  write_run_outputs({config, options, run.scene, run.stability, run.build_s, recorder}, &result);
  return result;
}

}  // namespace fragsim
