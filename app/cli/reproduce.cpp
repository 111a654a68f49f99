// SPDX-License-Identifier: GPL-3.0-or-later
// `fragsim reproduce`: the paper's sweeps and the one report, docs/reproduction.md.
#include <memory>

#include "app/cli/cli.h"
#include "app/lib/reproduce.h"

namespace fragsim::cli {

Command add_reproduce(CLI::App& app) {
  auto options = std::make_shared<ReproduceOptions>();
  CLI::App* reproduce = app.add_subcommand(
      "reproduce", "run the table2, paper, potential, tmax and energy sweeps and write docs/reproduction.md");
  reproduce->add_option("--out", options->out_dir, "sweep outputs")->capture_default_str()->check(kNonEmptyPath);
  reproduce->add_option("--doc", options->doc, "the report to write")->capture_default_str()->check(kNonEmptyPath);
  reproduce->add_option("--seeds", options->seeds, "seeds per point (default: the sweep files', 8)");
  reproduce->add_option("--threads", options->threads, "parallel runs (default: all cores)")->check(kThreadCount);
  reproduce->add_option(
      "--set", options->sets,
      "override a key in every run of every sweep: section.key=value (repeatable; not a key a sweep varies)");
  return {reproduce, [options] {
            ReproduceOptions o = *options;
            o.progress = true;
            return run_reproduction(o) ? 1 : 0;
          }};
}

}  // namespace fragsim::cli
