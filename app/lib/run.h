// SPDX-License-Identifier: GPL-3.0-or-later
// Headless runs: build a scene from a config, step it to the stop rule, write the outputs.
//
// run_headless is a list of named steps (run.cpp):
//   gate      output folder ready, scene built, time step checked against the Gear limit
//   loop      step; record the series, breaks and wave (run_record.h); guard against a blow-up;
//             apply the stop rule; checkpoint; honour an interrupt; progress
//   outputs   summary.json and the end-of-run tables (run_outputs.h), summary.json last
#pragma once

#include <atomic>
#include <csignal>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/lib/config.h"
#include "sim/wave.h"

namespace fragsim {

struct RunOptions {
  std::string out_dir;             // where the outputs go (created)
  bool progress = false;           // progress bar with ETA on stderr
  bool progress_lines = false;     // without progress: a line on stderr at each tenth of run.t_max
  int bootstrap = 200;             // bootstrap resamples of the power-law fit
  int threads = 1;                 // threads of the step (<= 0: all cores); results do not depend on it
  double checkpoint_every = 0;     // s of simulated time between checkpoints (0: none)
  bool allow_unstable_dt = false;  // skip check_stability (tests of the blow-up guard)
  bool allow_large = false;        // skip the memory check (--allow-large)
  // Set (by a signal handler) to end the run after the current step: outputs are written with
  // "complete": false, with a checkpoint to resume from.
  const volatile std::sig_atomic_t* interrupt = nullptr;
};

enum class StopReason { kQuietSteps, kTMax, kInterrupted };

// As summary.json writes it: "quiet_steps" (the stop rule, whether run.quiet_time or run.quiet_steps
// gave its count; the name is kept from when only the step count existed), "t_max", "interrupted".
const char* stop_reason_name(StopReason reason);
// In words, for the console: "the stop rule: no break for run.quiet_time", ...
std::string describe_stop(StopReason reason);

struct RunResult {
  bool complete = true;  // false when interrupted
  int64_t steps = 0;
  double sim_time_s = 0;
  double wall_s = 0;
  StopReason stop_reason = StopReason::kTMax;
  std::optional<WaveResult> wave;  // explosions: the compression front's arrival and speed
};

// The stop rule: a run ends once no beam has broken for run.quiet_time after the first break
// (breaking on), or at run.t_max. run.quiet_time is counted in whole steps: the first count of
// steps of run.dt that reaches it (300 at the paper's 3e-4 s and 1e-6 s). run.quiet_steps, when
// set (> 0), gives that count directly instead. Shared by run_headless, the GUI, the benchmarks
// and the Python module.
class StopRule {
 public:
  StopRule(const RunDef& run, const SceneDef& scene);
  // Called after each step: the reason to stop at this step, if any (t_max last).
  std::optional<StopReason> after_step(const World& world);
  int64_t max_steps() const { return max_steps_; }
  // The successive steps without a break that end the run.
  int64_t quiet_steps_needed() const { return quiet_steps_; }
  // What a checkpoint keeps of it (the steps since the last break; the count needed follows from
  // the checkpoint's config).
  int64_t quiet() const { return quiet_; }
  bool any_break() const { return any_break_; }
  void restore(int64_t quiet, bool any_break) { quiet_ = quiet, any_break_ = any_break; }

 private:
  int64_t quiet_steps_;
  int64_t max_steps_;
  bool breaking_enabled_;
  int64_t quiet_ = 0;
  bool any_break_ = false;
};

// The steps of `dt` (s) without a break that end a run: run.quiet_steps where set (> 0), else the
// smallest count whose time reaches run.quiet_time (a count within 1e-9 of a whole number is that
// number, so 3e-4 s / 1e-6 s is 300 despite rounding).
int64_t quiet_steps_for(const RunDef& run, double dt);

// Raised when the time step is clearly unstable; the message gives the estimate.
class StabilityError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The run blew up (non-finite state, or energy far above its input); the message gives the
// step, the time and the worst polygon, and the last good state was written as a checkpoint.
class BlowUpError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Checks run.dt against the stability estimate of the built world.
void check_stability(const World& world, const std::string& source);
void check_stability(const Stability& stability, const std::string& source);

// Called on the thread that runs the simulation, after step 0 and every `every` steps (and
// after the last step), with the World at that step. The renderer uses it to publish snapshots.
struct RunHooks {
  int every = 0;  // 0: never
  std::function<void(const World&)> on_frame;
  // Called once the run is accepted (output folder ready, time step checked), before the first
  // frame: where a caller clears what an earlier run left, so a refused run touches nothing.
  std::function<void()> on_start;
};

// load_config, and if it refuses the file or an override, removes out_dir/summary.json (an
// earlier run's summary must not sit in the folder looking like this run's) before rethrowing.
Config load_config_for_run(const std::string& path, const std::vector<std::string>& sets, const std::string& out_dir);

// 1 while a run is being set up (the lattice, the stability estimate: nothing there polls for a
// signal); run_headless clears it when its loop is about to start. A signal handler that finds
// it set ends the process at once, as nothing has been written yet (app/cli/common.cpp).
// An atomic, since the runs of a sweep clear it from several threads; lock-free, so the signal
// handler may read it.
extern std::atomic<bool> g_run_setting_up;
static_assert(std::atomic<bool>::is_always_lock_free, "read in a signal handler");

struct Checkpoint;
// resume: continue from a checkpoint of this config (fragsim resume) instead of the start.
RunResult run_headless(const Config& config, const RunOptions& options, const RunHooks& hooks = {},
                       const Checkpoint* resume = nullptr);

}  // namespace fragsim
