// SPDX-License-Identifier: GPL-3.0-or-later
// The `fragsim` command line: one file per subcommand (run.cpp, resume.cpp, ...), each adding
// its options to the app and returning the action that runs once the line is parsed; main.cpp
// lists them and maps errors to exit codes (2: config and command-line errors, 1: the rest).
#pragma once

#include <csignal>
#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "app/lib/config.h"

namespace fragsim {
struct Checkpoint;
struct RunResult;
}  // namespace fragsim

namespace fragsim::cli {

// A subcommand: its CLI11 node and what to run when it was given; the action's return is the
// process's exit code.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> action;
};

Command add_run(CLI::App& app);
Command add_resume(CLI::App& app);
Command add_sweep(CLI::App& app);
Command add_reproduce(CLI::App& app);
Command add_elastic(CLI::App& app);
Command add_render(CLI::App& app);
Command add_figures(CLI::App& app);
Command add_check_contacts(CLI::App& app);
Command add_keys(CLI::App& app);
Command add_scenes(CLI::App& app);
// The whole command line: the version flag and every subcommand (main.cpp; tests/fuzz/fuzz_cli
// parses with it without running an action).
std::vector<Command> add_commands(CLI::App& app);

// ---- shared by the subcommands (common.cpp)

// Set by SIGINT/SIGTERM once install_signal_handlers() ran: the run ends after the current step
// and writes its outputs, incomplete. A second signal ends the process at once.
extern volatile std::sig_atomic_t g_interrupt;
// While g_run_setting_up is set, a signal ends the process at once with exit 130, printing
// setup_message (a string that lives for the program; default: the run's "nothing was written").
void install_signal_handlers(const char* setup_message = nullptr);

// --out "" would fall back to the default folder without a word.
extern const CLI::Validator kNonEmptyPath;
// --checkpoint-every: a finite time > 0 (0 or -1 would write nothing without a word).
extern const CLI::Validator kPositiveSeconds;
// --threads: 0 (all cores) or a count.
extern const CLI::Validator kThreadCount;
// --seeds: a count >= 1 (0 ran one seed per point anyway).
extern const CLI::Validator kSeedCount;

// --vtk-every N and --vtk-compress (fragsim run and render): a VTK time series into DIR/vtk/ and
// DIR/fragsim.pvd (app/lib/vtk_writer.h). N is refused (exit 2) unless a whole number >= 1.
struct VtkArgs {
  int every = 0;          // steps between files (0: none)
  bool compress = false;  // zlib-compressed arrays
};
void add_vtk_options(CLI::App* app, VtkArgs* args);

// --quiet: nothing but errors (and warnings) on stderr; --summary: no progress, the result lines
// at the end; neither: progress on stderr (a bar on a terminal, a line per tenth of run.t_max
// otherwise) and the result lines.
enum class Verbosity { kQuiet, kSummary, kProgress };
struct OutputArgs {
  bool quiet = false, summary = false;
  Verbosity verbosity() const;
};
void add_output_options(CLI::App* app, OutputArgs* args);

// The line that says what a run that ended at run.t_max under the paper's contact law means
// (it never goes quiet: docs/model.md#contact-law); nothing for other runs.
void print_t_max_note(const Config& config, const RunResult& r);

// Runs a config (from the start, or from a checkpoint) with the CLI's options and signal
// handling, and prints the result; exit code 0, or 130 when interrupted. A run from the start
// writes the VTK series `vtk` asks for and removes an earlier one from out_dir (a resumed run
// leaves the interrupted run's series as it is and adds nothing to it).
int run_config(const Config& config, const std::string& out_dir, Verbosity verbosity, int threads,
               double checkpoint_every, const Checkpoint* resume, bool allow_large = false, const VtkArgs& vtk = {});

}  // namespace fragsim::cli
