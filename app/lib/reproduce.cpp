// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/lib/reproduce.h"

#include "app/lib/assets.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <thread>
#include <utility>

#include "app/lib/build_info.h"
#include "app/lib/format.h"
#include "app/lib/output.h"
#include "app/lib/sweep.h"
#include "app/lib/sweep_report.h"

namespace fragsim {
namespace fs = std::filesystem;
namespace {

// The report's opening, filled in by fill() (app/lib/sweep_report.h); each sweep's own report
// follows it, one heading level down.
constexpr const char* kIntroduction =
    "# Reproduction of Kun & Herrmann (1996): fragment mass exponents\n\n"
    "Generated on {date} by `fragsim reproduce{arguments}` ({build}), in {wall} s on {cores} cores of {cpu}. "
    "Do not edit by hand: rerun the command; finished runs in `{out}` are reused, so this time covers only the "
    "runs made by this invocation and the pooling; each sweep's \"Run time\" gives the sum of its distinct pooled "
    "runs' own wall times and the builds that made them.\n\n"
    "The paper's values are in the `paper beta` column; it pooled 32 seeds per entry. Ours are measured with the "
    "model of `docs/model.md`, not tuned to the paper. They are compared by `beta_large`, the exponent of the "
    "large fragments (the paper's \"limit of large fragments\"; its range chosen by a broken power-law fit, "
    "docs/model.md#beta-large, fixed before any comparison), with `beta_mle` beside it. Each table is followed by "
    "the points that agree within 1 or 2 standard errors and those that do not; differences beyond two standard "
    "errors are listed again under \"Where ours differs\".\n\n"
    "Sweeps `table2` and `paper` use the paper's contact force law (the default, `contacts.law = \"paper\"`). "
    "That law is not conservative: in these runs it feeds energy into the vibrating fragments, beams keep "
    "breaking and many runs end at `run.t_max` rather than by the stop rule (docs/model.md, \"contact law\"). "
    "Sweep `potential` repeats the experiments with the energy-conserving law `contacts.law = \"potential\"`. "
    "Sweep `tmax` runs the paper's explosion under both laws to run.t_max = 5, 10, 20 and 40 ms: how much the "
    "results depend on that limit. Sweep `energy` runs the paper's explosion at E0 = 5e9, 6.2e9 and 8.7e9 erg "
    "(the paper's E0, and the energies that give its \"average initial speed\" of 200 m/s as an RMS and as a "
    "mean) under both laws, with the measured initial speeds.\n\n";

struct Sweep {
  std::string name;
  SweepDef def;
  SweepOptions options;
};

// The five sweeps, each with its options; every config checked (and --set against them).
std::vector<Sweep> load_sweeps(const ReproduceOptions& options) {
  std::vector<Sweep> sweeps;
  for (const std::string name : {"table2", "paper", "potential", "tmax", "energy"}) {
    Sweep sweep{name, {}, {}};
    sweep.def = load_sweep(sweep_path(name));
    sweep.def.given = name;
    sweep.options.out_dir = options.out_dir + "/" + name;
    sweep.options.seeds = options.seeds;
    sweep.options.threads = options.threads;
    sweep.options.progress = options.progress;
    sweep.options.sets = options.sets;
    check_sweep(sweep.def, sweep.options);
    sweeps.push_back(std::move(sweep));
  }
  return sweeps;
}

// Copies a plot into figure_dir/NAME/ (NAME: the sweep's) with what redraws it there: its gnuplot
// script (PLOT.gp beside PLOT.png) and every file of the sweep folder that the script names in
// quotes (the pooled CSVs), at the same relative paths, so that `cd` there and `gnuplot PLOT.gp`
// draws it again. Returns whether the PNG was copied.
bool copy_plot(const fs::path& sweep_dir, const std::string& png, const fs::path& target) {
  std::error_code ec;
  const auto copy = [&](const std::string& file) {
    fs::create_directories((target / file).parent_path(), ec);
    fs::copy_file(sweep_dir / file, target / file, fs::copy_options::overwrite_existing, ec);
    return !ec;
  };
  if (!copy(png)) return false;
  const std::string script = fs::path(png).replace_extension(".gp").string();
  std::ifstream in(sweep_dir / script);
  if (!in || !copy(script)) return true;
  for (std::string line; std::getline(in, line);) {
    for (size_t open = line.find('\''); open != std::string::npos; open = line.find('\'', open + 1)) {
      const size_t close = line.find('\'', open + 1);
      if (close == std::string::npos) break;
      const std::string named = line.substr(open + 1, close - open - 1);
      if (!named.empty() && named != png && fs::path(named).is_relative() &&
          fs::is_regular_file(sweep_dir / named, ec))
        copy(named);
      open = close;
    }
  }
  return true;
}

// A sweep's report.md as a section of the document: its title replaced by "Sweep `NAME`", its
// headings one level down, its plots (with their scripts and data) copied into figure_dir/NAME/ and
// pointed at there.
std::string sweep_section(const Sweep& sweep, const fs::path& doc, const fs::path& figure_dir) {
  std::ifstream in(sweep.options.out_dir + "/report.md");
  std::string line;
  std::getline(in, line);  // the sweep report's own title
  std::string section = "## Sweep `" + sweep.name + "`\n";
  while (std::getline(in, line)) {
    const size_t open = line.find("](");
    if (line.rfind("![", 0) == 0 && open != std::string::npos && line.back() == ')') {
      const std::string file = line.substr(open + 2, line.size() - open - 3);
      if (copy_plot(sweep.options.out_dir, file, figure_dir / sweep.name))
        line = line.substr(0, open + 2) + (fs::path(doc.stem()) / sweep.name / file).string() + ")";
    }
    if (line.rfind("## ", 0) == 0) line = "#" + line;
    section += line + "\n";
  }
  return section + "\n";
}

// /proc/cpuinfo's model name, for the report's timing.
std::string cpu_name() {
  std::ifstream info("/proc/cpuinfo");
  for (std::string line; std::getline(info, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown CPU";
}

}  // namespace

int run_reproduction(const ReproduceOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path doc(options.doc);
  const fs::path doc_dir = doc.parent_path().empty() ? fs::path(".") : doc.parent_path();
  const fs::path figure_dir = doc_dir / doc.stem();
  const std::vector<Sweep> sweeps = load_sweeps(options);
  prepare_output_dir(doc_dir.string());
  prepare_output_dir(figure_dir.string());
  int failed = 0;
  std::string body;
  for (const Sweep& sweep : sweeps) {
    failed += run_sweep(sweep.def, sweep.options);
    body += sweep_section(sweep, doc, figure_dir);
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const std::string text =
      fill(kIntroduction, {{"date", utc_date()},
                           {"arguments", seeds_argument(options.seeds) + set_arguments(options.sets)},
                           {"build", build_identity()},
                           {"wall", format_fixed(wall, 0)},
                           {"cores", std::to_string(std::thread::hardware_concurrency())},
                           {"cpu", cpu_name()},
                           {"out", options.out_dir}}) +
      body;
  write_file_atomic(doc_dir.string(), doc.filename().string(), text);
  std::printf("reproduction report: %s\n", options.doc.c_str());
  return failed;
}

}  // namespace fragsim
