// SPDX-License-Identifier: GPL-3.0-or-later
// The outputs of a sweep (app/lib/sweep.h) once its points are pooled: DIR/pooled/*.csv, the
// gnuplot plots, DIR/results.csv and DIR/report.md. The report's prose is the set of templates
// at the top of sweep_report.cpp; numbers are printed by app/lib/format.h.
#pragma once

#include <chrono>
#include <initializer_list>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "app/lib/damage.h"
#include "app/lib/statistics.h"
#include "app/lib/sweep.h"

namespace fragsim {

// A point's runs pooled and fitted.
struct Pooled {
  int runs = 0;
  FragmentAnalysis fragments;
  GroupBootstrap by_run;  // beta_mle's bootstrap by resampling whole runs (statistics.h)
  std::vector<BrokenFractionBin> broken;
  double p0 = 0;          // the fraction of beams broken
  int runs_at_t_max = 0;  // runs that ended at run.t_max (summary.json's stop_reason)
  // Per run: its folder, its own wall time and the build that made it (summary.json's
  // fragsim_commit; runs made before the commit was recorded have none).
  struct RunInfo {
    std::string dir;
    double wall_s;
    std::string made_by;
  };
  std::vector<RunInfo> run_info;
  // Explosions: each run's figures for the damage and speed tables (app/lib/damage.h), and
  // whether the point breaks in compression too (breaking.mode = "all").
  std::vector<ExplosionFigures> explosion_runs;
  bool breaking_all = false;
};

// One point of the sweep: one value of one series, pooled over the seeds.
struct PooledPoint {
  size_t series = 0, value = 0;  // indices into SweepDef::series and its values
  std::optional<Pooled> pooled;  // nullopt: a run failed or is missing (listed in the report)
};

// What the report says beyond its points.
struct SweepTally {
  std::chrono::steady_clock::time_point start;              // when the command started
  size_t runs = 0, distinct = 0, run_now = 0;               // planned, distinct folders, run by this command
  std::string workers;                                      // "2 threads", "3 MPI workers"
  std::vector<std::pair<std::string, std::string>> failed;  // folder, error message
  std::vector<std::string> missing;                         // folders not finished (points left out)
  std::vector<std::string> lost;                            // folders an earlier attempt never finished
};

// Writes DIR/pooled/*.csv, the plots, DIR/results.csv and DIR/report.md.
void write_sweep_outputs(const SweepDef& def, const SweepOptions& options, const std::vector<PooledPoint>& points,
                         const SweepTally& tally);

// ---- shared with `fragsim reproduce` (app/lib/reproduce.cpp)

// The report template's text with each {name} replaced by its value; throws std::logic_error
// on a {name} without a value.
std::string fill(const char* text, std::initializer_list<std::pair<const char*, std::string>> values);
// " --set a=1 --set b=2": the overrides as the command line gave them, for a report's command.
std::string set_arguments(const std::vector<std::string>& sets);
// " --seeds N" where the command line overrode the seed count, else "".
std::string seeds_argument(int seeds);
// Today's date in UTC, YYYY-MM-DD.
std::string utc_date();

}  // namespace fragsim
