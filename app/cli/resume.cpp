// SPDX-License-Identifier: GPL-3.0-or-later
// `fragsim resume DIR`: continue a run from DIR/checkpoint.bin, bit for bit; --set run.t_max or
// run.quiet_time or run.quiet_steps continues it past its end.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli/cli.h"
#include "app/lib/checkpoint.h"
#include "app/lib/config.h"

namespace fragsim::cli {
namespace {

// The keys a resumed run may change: they move the stop, not the physics of the steps done.
bool safe_to_change(const std::string& set) {
  for (const char* key : {"run.t_max=", "run.quiet_time=", "run.quiet_steps="})
    if (set.rfind(key, 0) == 0) return true;
  return false;
}

// Whether DIR/summary.json says "complete": true (the run ended by its stop rule or run.t_max).
bool summary_complete(const std::string& dir) {
  std::ifstream in(dir + "/summary.json");
  std::stringstream text;
  text << in.rdbuf();
  return text.str().find("\"complete\": true") != std::string::npos;
}

}  // namespace

Command add_resume(CLI::App& app) {
  struct Args {
    std::string dir;
    OutputArgs output;
    int threads = 0;
    double checkpoint_every = 0;
    std::vector<std::string> sets;
  };
  auto args = std::make_shared<Args>();
  CLI::App* resume =
      app.add_subcommand("resume", "continue a run from DIR/checkpoint.bin (bit-identical to an uninterrupted run)");
  resume->add_option("dir", args->dir, "the run's output folder")->required();
  resume->add_option("--set", args->sets,
                     "continue past the end: run.t_max=T, run.quiet_time=T or run.quiet_steps=N (repeatable)");
  resume->add_option("--threads", args->threads, "threads of the step (default 0: all cores)")->check(kThreadCount);
  resume
      ->add_option("--checkpoint-every", args->checkpoint_every, "keep writing checkpoints every T s of simulated time")
      ->check(kPositiveSeconds);
  add_output_options(resume, &args->output);
  return {resume, [args] {
            for (const std::string& set : args->sets)
              if (!safe_to_change(set))
                throw ConfigError("--set " + set +
                                  ": a resumed run can change only run.t_max, run.quiet_time and run.quiet_steps "
                                  "(other keys would change the steps already done)");
            const std::string path = args->dir + "/" + kCheckpointFile;
            std::error_code ec;
            if (!std::filesystem::is_directory(args->dir, ec))
              throw ConfigError(args->dir + ": no such folder (resume takes a run's output folder)");
            if (!std::filesystem::exists(path, ec))
              throw ConfigError(path +
                                " does not exist: a run leaves one when it is interrupted, or every T s "
                                "when it was started with --checkpoint-every T");
            if (args->sets.empty() && summary_complete(args->dir)) {
              if (args->output.verbosity() != Verbosity::kQuiet)
                std::printf("%s: the run is complete (summary.json); nothing to do (--set run.t_max=T continues it)\n",
                            args->dir.c_str());
              return 0;
            }
            const Checkpoint checkpoint = read_checkpoint(path);
            Config config = parse_config(checkpoint.config_toml, path, args->sets);
            config.name = checkpoint.scene_name;
            // run.quiet_steps > 0 overrides run.quiet_time (docs/model.md#stop-rule), and a checkpoint
            // made before run.quiet_time existed holds quiet_steps = 300: a --set run.quiet_time would
            // then change nothing. Given without run.quiet_steps, the time is the rule.
            const auto given = [&](const char* key) {
              return std::any_of(args->sets.begin(), args->sets.end(),
                                 [&](const std::string& set) { return set.rfind(key, 0) == 0; });
            };
            if (given("run.quiet_time=") && !given("run.quiet_steps=")) config.run.quiet_steps = 0;
            return run_config(config, args->dir, args->output.verbosity(), args->threads, args->checkpoint_every,
                              &checkpoint);
          }};
}

}  // namespace fragsim::cli
