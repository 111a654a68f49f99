// SPDX-License-Identifier: GPL-3.0-or-later
// Parameter sweeps: a list of series, each varying one key over values, times seeds
// (`fragsim sweep SWEEP.toml --out DIR`). Runs go in parallel on local threads or MPI ranks
// (app/lib/worker_pool.h); finished runs (complete summary.json with the same config hash) are
// skipped, so an interrupted sweep resumes. Fragment masses are pooled over seeds per point and
// fitted (app/lib/statistics.h); DIR/report.md (app/lib/sweep_report.h) has a table like the
// paper's Table 2.
#pragma once

#include <csignal>
#include <optional>
#include <string>
#include <vector>

namespace fragsim {

struct SweepSeries {
  std::string name;
  std::string scene;              // scene name or path; empty: the sweep's
  std::vector<std::string> sets;  // overrides for the whole series
  std::string vary;               // the key varied
  std::vector<double> values;
  std::vector<double> paper_beta;  // the paper's exponent per value (optional, for the report)
};

struct SweepDef {
  std::string source;  // the sweep file
  std::string given;   // the sweep as the user named it (a name or a path), for reports
  std::string title;
  std::string scene = "explosion";
  std::vector<std::string> sets;  // overrides for every run
  int seeds = 8;
  int first_seed = 1;
  int bootstrap = 200;  // resamples of the pooled fits
  std::vector<SweepSeries> series;
};

// Parses a sweep TOML file; throws ConfigError naming the file, line and key.
SweepDef load_sweep(const std::string& path);

struct SweepOptions {
  std::string out_dir;
  int threads = 0;                // 0: all cores
  int seeds = 0;                  // > 0: override the file's seed count
  std::vector<std::string> sets;  // extra overrides for every run (after the file's)
  bool progress = false;
  std::optional<int> only_seed;  // run only this seed's runs (one task of a job array)
  bool merge = false;            // run nothing: pool and report what is finished
  bool allow_large = false;      // skip the memory check (--allow-large)
  // Set (by a signal handler) to stop the sweep: the runs in flight end after their current step
  // (written "complete": false), no further run starts, nothing is pooled.
  const volatile std::sig_atomic_t* interrupt = nullptr;
};

// Runs (or resumes) the sweep and writes DIR/report.md, DIR/results.csv and DIR/pooled/*.csv.
// Refused (ConfigError) when its parallel runs together would need more memory than is available
// (resources.h). Interrupted (options.interrupt), it says which runs and points are complete and
// writes no report.
// Under mpirun (app/lib/mpi_dispatch.h) rank 0 hands the runs to the other ranks and reports.
// Returns the number of runs that failed or are missing (listed in the report).
int run_sweep(const SweepDef& def, const SweepOptions& options);

// Checks every run's config, and the --set options against the series, without running or
// writing anything; throws ConfigError naming the sweep file and the fault.
void check_sweep(const SweepDef& def, const SweepOptions& options);

// The seeds per point: options.seeds where it overrides the file, else the file's.
int seeds_per_point(const SweepDef& def, const SweepOptions& options);

}  // namespace fragsim
