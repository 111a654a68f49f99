// SPDX-License-Identifier: GPL-3.0-or-later
// `fragsim sweep SWEEP`: a parameter sweep over seeds, in parallel, pooled and fitted.
#include <algorithm>
#include <memory>
#include <vector>

#include "app/cli/cli.h"
#include "app/lib/assets.h"
#include "app/lib/config.h"
#include "app/lib/format.h"
#include "app/lib/sweep.h"

namespace fragsim::cli {
namespace {

// The same value twice in a series would run (and pool) the same point twice.
void check_distinct_points(const SweepDef& def) {
  for (const SweepSeries& series : def.series) {
    std::vector<double> values = series.values;
    std::sort(values.begin(), values.end());
    const auto twice = std::adjacent_find(values.begin(), values.end());
    if (twice != values.end())
      throw ConfigError(def.source + ": series '" + series.name + "': " + series.vary + " = " + format_general(*twice) +
                        " is given twice (each point once)");
  }
}

}  // namespace

Command add_sweep(CLI::App& app) {
  struct Args {
    std::string file;
    SweepOptions options;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  SweepOptions& o = args->options;
  CLI::App* sweep =
      app.add_subcommand("sweep", "run a parameter sweep over seeds in parallel, pool and fit the fragments");
  sweep
      ->add_option("sweep", args->file,
                   "sweep file, or a name from assets/sweeps (table2, paper, potential, tmax, energy)")
      ->required();
  sweep->add_option("--out", o.out_dir, "output folder (default: out/sweep-<title>)")->check(kNonEmptyPath);
  sweep->add_option("--seeds", o.seeds, "seeds per point (overrides the file)")->check(kSeedCount);
  sweep->add_option("--threads", o.threads, "parallel runs (default: all cores)")->check(kThreadCount);
  sweep->add_option("--set", o.sets, "override a key in every run: section.key=value (repeatable)");
  sweep->add_option("--only-seed", o.only_seed, "run only this seed's runs (one task of a job array)");
  sweep->add_flag("--merge", o.merge, "run nothing: pool the finished runs and write the report");
  sweep->add_flag("--quiet", args->quiet, "no per-run progress lines");
  sweep->add_flag("--allow-large", o.allow_large,
                  "run even when the parallel runs' memory estimate exceeds the available memory");
  return {sweep, [args] {
            // Planning and pooling end at once on a signal (nothing there is half-written); the
            // runs end after their current step, and the sweep says what it kept.
            install_signal_handlers(
                "interrupted while the sweep was planning or pooling: the finished runs are kept in DIR/runs/, no "
                "report was written; the same command continues\n");
            SweepOptions options = args->options;
            options.interrupt = &g_interrupt;
            options.progress = !args->quiet;
            SweepDef def = load_sweep(sweep_path(args->file));
            def.given = args->file;
            check_distinct_points(def);
            if (options.out_dir.empty()) options.out_dir = "out/sweep-" + def.title;
            const int missing = run_sweep(def, options);
            if (g_interrupt) return 130;
            return missing ? 1 : 0;
          }};
}

}  // namespace fragsim::cli
