// SPDX-License-Identifier: GPL-3.0-or-later
// Sections: parsing | the run list | running | pooling | run_sweep. What is written from the
// pooled points (the tables, plots and report) is app/lib/sweep_report.cpp's.
#include "app/lib/sweep.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>
#include "app/lib/toml.h"

#include "app/lib/config.h"
#include "app/lib/format.h"
#include "app/lib/mpi_dispatch.h"
#include "app/lib/output.h"
#include "app/lib/resources.h"
#include "app/lib/run.h"
#include "app/lib/statistics.h"
#include "app/lib/sweep_report.h"
#include "app/lib/worker_pool.h"

namespace fragsim {
namespace fs = std::filesystem;
namespace {

// ---------------------------------------------------------------- parsing

std::string at(const std::string& source, const toml::node& node) {
  const auto line = node.source().begin.line;
  return line > 0 ? source + ":" + std::to_string(line) : source;
}

std::vector<std::string> string_list(const toml::node& node, const std::string& source, const std::string& key) {
  std::vector<std::string> out;
  const auto* array = node.as_array();
  if (!array) throw ConfigError(at(source, node) + ": " + key + " must be an array of \"section.key=value\" strings");
  for (const auto& item : *array) {
    if (!item.is_string()) throw ConfigError(at(source, item) + ": " + key + " must hold strings");
    out.push_back(item.as_string()->get());
  }
  return out;
}

std::vector<double> number_list(const toml::node& node, const std::string& source, const std::string& key) {
  std::vector<double> out;
  const auto* array = node.as_array();
  if (!array) throw ConfigError(at(source, node) + ": " + key + " must be an array of numbers");
  for (const auto& item : *array) {
    if (auto v = item.as_floating_point())
      out.push_back(v->get());
    else if (auto i = item.as_integer())
      out.push_back(static_cast<double>(i->get()));
    else
      throw ConfigError(at(source, item) + ": " + key + " must hold numbers");
  }
  return out;
}

int positive_int(const toml::node& node, const std::string& source, const std::string& key, int minimum) {
  const auto* v = node.as_integer();
  if (!v || v->get() < minimum)
    throw ConfigError(at(source, node) + ": " + key + " must be an integer >= " + std::to_string(minimum));
  return static_cast<int>(v->get());
}

std::string text(const toml::node& node, const std::string& source, const std::string& key) {
  if (!node.is_string()) throw ConfigError(at(source, node) + ": " + key + " must be a string");
  return node.as_string()->get();
}

// The sweep file parsed; a TOML error becomes a ConfigError naming the file and line.
toml::table parse_sweep_file(const std::string& path) {
  try {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ConfigError(path + ": cannot open the sweep file");
    std::stringstream buffer;
    buffer << in.rdbuf();
    check_toml_input(buffer.str(), path);
    return toml::parse(buffer.str(), path);
  } catch (const toml::parse_error& e) {
    const auto line = e.source().begin.line;
    throw ConfigError(path + (line ? ":" + std::to_string(line) : std::string()) + ": " + std::string(e.description()));
  }
}

// [sweep]: the title, base scene, overrides, seeds and bootstrap.
void read_sweep_table(const toml::node& node, const std::string& path, SweepDef* def) {
  const auto* t = node.as_table();
  if (!t) throw ConfigError(at(path, node) + ": [sweep] must be a table");
  for (const auto& [sk, sn] : *t) {
    const std::string name = "sweep." + std::string(sk.str());
    if (name == "sweep.title")
      def->title = text(sn, path, name);
    else if (name == "sweep.scene")
      def->scene = text(sn, path, name);
    else if (name == "sweep.set")
      def->sets = string_list(sn, path, name);
    else if (name == "sweep.seeds")
      def->seeds = positive_int(sn, path, name, 1);
    else if (name == "sweep.first_seed")
      def->first_seed = positive_int(sn, path, name, 0);
    else if (name == "sweep.bootstrap")
      def->bootstrap = positive_int(sn, path, name, 0);
    else
      throw ConfigError(at(path, sn) + ": unknown key '" + name + "'");
  }
}

// One [[series]].
SweepSeries read_series(const toml::node& item, const std::string& path) {
  const auto* t = item.as_table();
  if (!t) throw ConfigError(at(path, item) + ": series must be written [[series]]");
  SweepSeries s;
  for (const auto& [sk, sn] : *t) {
    const std::string name = "series." + std::string(sk.str());
    if (name == "series.name")
      s.name = text(sn, path, name);
    else if (name == "series.scene")
      s.scene = text(sn, path, name);
    else if (name == "series.set")
      s.sets = string_list(sn, path, name);
    else if (name == "series.vary")
      s.vary = text(sn, path, name);
    else if (name == "series.values")
      s.values = number_list(sn, path, name);
    else if (name == "series.paper_beta")
      s.paper_beta = number_list(sn, path, name);
    else
      throw ConfigError(at(path, sn) + ": unknown key '" + name + "'");
  }
  if (s.vary.empty() || s.values.empty())
    throw ConfigError(at(path, item) + ": a series needs vary = \"section.key\" and values = [...]");
  if (!s.paper_beta.empty() && s.paper_beta.size() != s.values.size())
    throw ConfigError(at(path, item) + ": series.paper_beta must have one entry per value");
  if (s.name.empty()) s.name = s.vary;
  return s;
}

// ---------------------------------------------------------------- the run list

struct PlannedRun {
  int series, value, seed;
  std::string dir;  // DIR/runs/s<series>_v<value>_seed<seed>, or an earlier run's of the same config
  Config config;
  std::string hash;  // run_hash(config)
};

// The hash by which a finished run is recognised: summary.json's config_hash (app/lib/run_outputs.cpp),
// over every key, the run keys (run.t_max, ...) included.
std::string run_hash(const Config& config) { return config_hash(config); }

std::string scene_path(const SweepDef& def, const std::string& scene) {
  if (scene.find('/') == std::string::npos && scene.find(".toml") == std::string::npos)
    return resolve_scene_path(scene);
  fs::path p(scene);
  if (p.is_relative()) p = fs::path(def.source).parent_path() / p;
  return p.string();
}

// The key of an override "section.key=value", without surrounding blanks.
std::string override_key(const std::string& set) {
  std::string key = set.substr(0, set.find('='));
  key.erase(0, key.find_first_not_of(" \t"));
  key.erase(key.find_last_not_of(" \t") + 1);
  return key;
}

// The file's own [sweep] set and the --set options, each on its own (key, type, range): an error
// there is the file's or the command line's, not a series'. Checks across keys need a series' own
// values, so they come with each run's config (plan_run).
void check_overrides(const SweepDef& def, const SweepOptions& options) {
  const auto check = [&](const std::vector<std::string>& sets, const std::string& where) {
    for (const std::string& set : sets) {
      try {
        check_override(set);
      } catch (const ConfigError& e) {
        throw ConfigError(def.source + ": " + where + ": " + e.what());
      }
    }
  };
  check(def.sets, "[sweep] set");
  check(options.sets, "the command's --set");
}

// A --set comes after a series' own settings, so one of the key it varies (or solid.seed) would
// replace every value (every seed), and one of a key it sets would make it the same as another
// series: refused rather than silently making points identical.
void check_series_overrides(const SweepDef& def, const SweepSeries& series, const std::vector<std::string>& sets) {
  for (const std::string& set : sets) {
    const std::string key = override_key(set);
    if (key == series.vary || key == "solid.seed")
      throw ConfigError(def.source + ": --set " + set + ": series '" + series.name + "' varies " + key +
                        (key == "solid.seed" ? std::string(" over the seeds (use --seeds, or first_seed in the file)")
                                             : std::string(" (change its values in the sweep file instead)")));
    for (const std::string& own : series.sets)
      if (override_key(own) == key)
        throw ConfigError(def.source + ": --set " + set + ": series '" + series.name + "' sets " + own +
                          " itself (change it in the sweep file instead)");
  }
}

// One run of series s, value v: its config from the scene file and the overrides in the order
// they apply (the sweep's, the series', the value, the seed, the command line's).
PlannedRun plan_run(const SweepDef& def, const SweepOptions& options, size_t s, size_t v, int seed,
                    const std::string& scene, const std::vector<PlannedRun>& earlier) {
  const SweepSeries& series = def.series[s];
  std::vector<std::string> sets = def.sets;
  sets.insert(sets.end(), series.sets.begin(), series.sets.end());
  sets.push_back(series.vary + "=" + format_general(series.values[v], 12));  // 12 digits read back by TOML
  sets.push_back("solid.seed=" + std::to_string(seed));
  sets.insert(sets.end(), options.sets.begin(), options.sets.end());
  PlannedRun r{static_cast<int>(s), static_cast<int>(v), seed, "", Config{}, ""};
  try {
    r.config = load_config(scene, sets);
  } catch (const ConfigError& e) {
    throw ConfigError(def.source + ": series '" + series.name + "': " + e.what());
  }
  r.hash = run_hash(r.config);
  r.dir = options.out_dir + "/runs/s" + std::to_string(s) + "_v" + std::to_string(v) + "_seed" + std::to_string(seed);
  // The same resolved config in two series (Table 2's t_eps = 3 %, t_theta = 4 deg) is run
  // once: both points read the first one's folder.
  const auto same = std::find_if(earlier.begin(), earlier.end(), [&](const PlannedRun& e) { return e.hash == r.hash; });
  if (same != earlier.end()) r.dir = same->dir;
  return r;
}

// Every run of the sweep, series by series, value by value, seed by seed; every config checked.
std::vector<PlannedRun> plan(const SweepDef& def, const SweepOptions& options) {
  check_overrides(def, options);
  std::vector<PlannedRun> runs;
  for (size_t s = 0; s < def.series.size(); ++s) {
    const SweepSeries& series = def.series[s];
    check_series_overrides(def, series, options.sets);
    const std::string scene = scene_path(def, series.scene.empty() ? def.scene : series.scene);
    for (size_t v = 0; v < series.values.size(); ++v)
      for (int k = 0; k < seeds_per_point(def, options); ++k)
        runs.push_back(plan_run(def, options, s, v, def.first_seed + k, scene, runs));
  }
  return runs;
}

// plan(), where a refused sweep must not leave an earlier attempt's report looking like its own.
std::vector<PlannedRun> plan_or_withdraw_report(const SweepDef& def, const SweepOptions& options) {
  try {
    return plan(def, options);
  } catch (...) {
    std::error_code ec;
    if (fs::is_directory(options.out_dir, ec)) remove_output(options.out_dir, "report.md");
    throw;
  }
}

bool finished(const PlannedRun& r) {
  std::ifstream in(r.dir + "/summary.json");
  if (!in) return false;
  try {
    const auto j = nlohmann::json::parse(in);
    return j.value("complete", false) && j.value("config_hash", std::string()) == r.hash;
  } catch (const std::exception&) {
    return false;
  }
}

// The runs this command runs: each folder once (a shared one by its first run), unless it is
// finished; only one seed's with --only-seed; none with --merge.
std::vector<size_t> runs_to_do(const std::vector<PlannedRun>& runs, const SweepOptions& options) {
  std::vector<size_t> todo;
  if (options.merge) return todo;
  for (size_t k = 0; k < runs.size(); ++k) {
    const auto same_dir = [&](const PlannedRun& r) { return r.dir == runs[k].dir; };
    const auto here = runs.begin() + static_cast<std::ptrdiff_t>(k);
    const bool shared = std::find_if(runs.begin(), here, same_dir) != here;
    if (shared || (options.only_seed && runs[k].seed != *options.only_seed)) continue;
    if (!finished(runs[k])) todo.push_back(k);
  }
  return todo;
}

// ---------------------------------------------------------------- running

// The ledger (DIR/ledger.csv) records each run handed out and each run finished, so that runs
// held by a worker that was killed are known to the next attempt, which reports them.
class Ledger {
 public:
  // Reads the previous attempt's ledger, then starts this attempt's in its place.
  explicit Ledger(const std::string& path) {
    std::ifstream previous(path);
    std::map<std::string, int> open;  // folder -> times started minus times finished
    for (std::string line; std::getline(previous, line);) {
      const size_t comma = line.find(',');
      if (comma == std::string::npos) continue;
      const std::string what = line.substr(0, comma), rest = line.substr(comma + 1);
      const std::string dir = rest.substr(0, rest.find(','));
      if (what == "started")
        ++open[dir];
      else if (what == "finished")
        --open[dir];
    }
    for (const auto& [dir, count] : open)
      if (count > 0) lost_.push_back(dir);
    out_.open(path, std::ios::trunc);
  }
  // The runs the previous attempt handed out and never saw finish.
  const std::vector<std::string>& lost() const { return lost_; }
  void started(const std::string& dir) { out_ << "started," << dir << "\n" << std::flush; }
  void finished(const std::string& dir, bool ok) {
    out_ << "finished," << dir << "," << (ok ? "ok" : "failed") << "\n" << std::flush;
  }

 private:
  std::vector<std::string> lost_;
  std::ofstream out_;
};

// "2 threads", "3 MPI workers": who runs the runs, for the console and the report.
std::string workers_text(int threads) {
  if (mpi_size() > 1) return std::to_string(mpi_size() - 1) + " MPI workers";
  return std::to_string(threads) + (threads == 1 ? " thread" : " threads");
}

// What an interrupted run's or an unstarted run's error says.
constexpr const char* kInterruptedRun = "interrupted";

bool interrupted(const SweepOptions& options) { return options.interrupt && *options.interrupt; }

// One run, on a worker: "" or its error message; after an interrupt none starts.
std::string execute_run(const PlannedRun& r, const SweepOptions& options) {
  if (interrupted(options)) return kInterruptedRun;
  try {
    RunOptions o;
    o.out_dir = r.dir;
    o.bootstrap = 50;  // per-run fits are indicative; the pooled fit is the result
    o.interrupt = options.interrupt;
    o.allow_large = options.allow_large;
    if (!run_headless(r.config, o).complete) return kInterruptedRun;
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

// The progress of a sweep: the runs and points finished, and the time left at the pace so far.
class SweepProgress {
 public:
  SweepProgress(const SweepDef& def, const std::vector<PlannedRun>& runs, const std::vector<size_t>& todo)
      : def_(def), runs_(runs), todo_(todo.size()), start_(std::chrono::steady_clock::now()) {
    for (size_t k : todo) pending_.insert(runs[k].dir);
    for (size_t s = 0; s < def.series.size(); ++s)
      for (size_t v = 0; v < def.series[s].values.size(); ++v) points_.push_back({s, v});
  }

  void finished(size_t k, bool ok) {
    ++done_;
    pending_.erase(runs_[k].dir);
    if (!ok) failed_.insert(runs_[k].dir);
  }

  // A point is finished when none of its runs is still to run or failed.
  bool point_finished(size_t s, size_t v) const {
    for (const PlannedRun& r : runs_)
      if (r.series == static_cast<int>(s) && r.value == static_cast<int>(v) &&
          (pending_.count(r.dir) || failed_.count(r.dir)))
        return false;
    return true;
  }
  size_t points_finished() const {
    size_t n = 0;
    for (const auto& [s, v] : points_) n += point_finished(s, v);
    return n;
  }
  // "E: material.E = 4e+09, ...": the finished points by series and value.
  std::string finished_point_names() const {
    std::string names;
    for (const auto& [s, v] : points_)
      if (point_finished(s, v))
        names += (names.empty() ? "" : ", ") + def_.series[s].name + ": " + def_.series[s].vary + " = " +
                 format_general(def_.series[s].values[v]);
    return names;
  }
  size_t points() const { return points_.size(); }
  size_t done() const { return done_; }

  // "[3/12] DIR, 1 of 4 points finished, 12 s elapsed, ETA 36 s"
  std::string line(size_t k) const {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = done_ > 0 ? elapsed * static_cast<double>(todo_ - done_) / static_cast<double>(done_) : 0;
    return "[" + std::to_string(done_) + "/" + std::to_string(todo_) + "] " + runs_[k].dir + ", " +
           std::to_string(points_finished()) + " of " + std::to_string(points_.size()) + " points finished, " +
           format_general(elapsed, 3) + " s elapsed, ETA " + format_general(eta, 3) + " s";
  }

 private:
  const SweepDef& def_;
  const std::vector<PlannedRun>& runs_;
  size_t todo_, done_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::set<std::string> pending_, failed_;
  std::vector<std::pair<size_t, size_t>> points_;
};

struct Dispatched {
  JobFailures failed;             // run index -> error message
  std::vector<std::string> lost;  // the ledger's
  size_t interrupted = 0;         // runs ended early or never started after an interrupt
  size_t points_finished = 0, points = 0;
  std::string finished_points;  // their names (SweepProgress::finished_point_names)
};

// Runs todo on the workers (threads, or MPI ranks), keeping the ledger and the progress lines.
// nullopt on an MPI worker rank, whose runs are written.
std::optional<Dispatched> dispatch(const SweepDef& def, const std::vector<PlannedRun>& runs,
                                   const std::vector<size_t>& todo, const SweepOptions& options, int threads) {
  std::optional<Ledger> ledger;  // rank 0's: the callbacks below run there (worker_pool.h)
  if (mpi_rank() == 0) ledger.emplace(options.out_dir + "/ledger.csv");
  SweepProgress progress(def, runs, todo);
  Jobs jobs;
  jobs.todo = todo;
  jobs.execute = [&](size_t k) { return execute_run(runs[k], options); };
  jobs.on_start = [&](size_t k) {
    if (!interrupted(options)) ledger->started(runs[k].dir);
  };
  jobs.on_finish = [&](size_t k, const std::string& error) {
    if (error == kInterruptedRun) return;  // not run, or ended early: neither finished nor failed
    ledger->finished(runs[k].dir, error.empty());
    progress.finished(k, error.empty());
    if (options.progress)
      std::fprintf(stderr, "  %s%s\n", progress.line(k).c_str(), error.empty() ? "" : (": FAILED: " + error).c_str());
  };
  std::optional<JobFailures> failed = run_jobs(jobs, threads);
  if (!failed) return std::nullopt;
  Dispatched d{std::move(*failed),         ledger->lost(),    0,
               progress.points_finished(), progress.points(), progress.finished_point_names()};
  for (auto it = d.failed.begin(); it != d.failed.end();)
    if (it->second == kInterruptedRun)
      ++d.interrupted, it = d.failed.erase(it);
    else
      ++it;
  return d;
}

// ---------------------------------------------------------------- pooling

// The cells of a CSV line written by run_headless (no quoted commas in those files).
std::vector<std::string> csv_cells(const std::string& line) {
  std::vector<std::string> cells;
  std::stringstream s(line);
  for (std::string cell; std::getline(s, cell, ',');) cells.push_back(cell);
  return cells;
}

// Reads the named columns of a CSV file written by run_headless.
std::vector<std::vector<double>> read_columns(const std::string& path, const std::vector<std::string>& names) {
  std::ifstream in(path);
  if (!in) throw OutputError(path + ": cannot read");
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = csv_cells(line);
  std::vector<size_t> index;
  for (const auto& n : names) {
    const auto it = std::find(header.begin(), header.end(), n);
    if (it == header.end()) throw OutputError(path + ": no column " + n);
    index.push_back(static_cast<size_t>(it - header.begin()));
  }
  std::vector<std::vector<double>> out(names.size());
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = csv_cells(line);
    for (size_t c = 0; c < index.size(); ++c) out[c].push_back(std::stod(cells.at(index[c])));
  }
  return out;
}

// A run's wall time and the build that made it, from its summary.json.
Pooled::RunInfo run_info(const std::string& dir, const nlohmann::json& summary) {
  const std::string version = summary.value("fragsim_version", std::string());
  const std::string commit = summary.value("fragsim_commit", std::string());
  const std::string made_by = version.empty() && commit.empty()
                                  ? std::string("build not recorded")
                                  : "fragsim " + (version.empty() ? std::string("(version not recorded)") : version) +
                                        (commit.empty() ? std::string(", commit not recorded") : ", commit " + commit);
  return {dir, summary.value("wall_s", 0.0), made_by};
}

// The fragments and beams of a point's runs pooled, and fitted.
Pooled pool(const std::vector<const PlannedRun*>& runs, int bootstrap) {
  Pooled p;
  std::vector<double> masses, s_over_l;
  std::vector<int> polygons;
  std::vector<uint8_t> broken;
  std::vector<std::vector<double>> multi_by_run;  // each run's fragments of 2+ polygons
  for (const PlannedRun* r : runs) {
    const auto f = read_columns(r->dir + "/fragments.csv", {"mass_g", "polygons"});
    masses.insert(masses.end(), f[0].begin(), f[0].end());
    for (double n : f[1]) polygons.push_back(static_cast<int>(n));
    multi_by_run.emplace_back();
    for (size_t k = 0; k < f[0].size(); ++k)
      if (f[1][k] != 1) multi_by_run.back().push_back(f[0][k]);
    const auto b = read_columns(r->dir + "/beams.csv", {"s_over_l", "broken"});
    s_over_l.insert(s_over_l.end(), b[0].begin(), b[0].end());
    for (double x : b[1]) broken.push_back(x != 0);
    std::ifstream in(r->dir + "/summary.json");
    const auto summary = nlohmann::json::parse(in);
    p.run_info.push_back(run_info(r->dir, summary));
    p.runs_at_t_max += summary.value("stop_reason", std::string("?")) == "t_max";
    if (const auto figures = explosion_figures(summary)) p.explosion_runs.push_back(*figures);
    p.breaking_all = r->config.scene.physics.break_mode == BreakMode::kAll;
    ++p.runs;
  }
  p.fragments = analyse_fragments(masses, polygons, bootstrap);
  // One run has no spread between runs to resample: no bootstrap by runs (an empty cell, not 0).
  if (p.fragments.mle.valid && runs.size() > 1) p.by_run = group_bootstrap(multi_by_run, 10, bootstrap);
  p.broken = broken_fraction(s_over_l, broken, 20);
  p.p0 = broken.empty() ? 0 : std::count(broken.begin(), broken.end(), 1) / static_cast<double>(broken.size());
  return p;
}

// A point's finished runs; complete = false where one of its runs failed or is missing.
struct PointRuns {
  size_t series, value;
  std::vector<const PlannedRun*> runs;
  bool complete = true;
};

// Each point's runs, series by series, value by value; the missing runs appended to *missing.
std::vector<PointRuns> point_runs(const SweepDef& def, const std::vector<PlannedRun>& runs, const JobFailures& failed,
                                  std::vector<std::string>* missing) {
  std::vector<PointRuns> points;
  for (size_t s = 0; s < def.series.size(); ++s)
    for (size_t v = 0; v < def.series[s].values.size(); ++v) {
      PointRuns point{s, v, {}, true};
      for (const PlannedRun& r : runs) {
        if (r.series != static_cast<int>(s) || r.value != static_cast<int>(v)) continue;
        const bool run_failed =
            std::any_of(failed.begin(), failed.end(), [&](const auto& f) { return runs[f.first].dir == r.dir; });
        if (run_failed)
          point.complete = false;
        else if (!finished(r))
          missing->push_back(r.dir), point.complete = false;
        else
          point.runs.push_back(&r);
      }
      point.complete = point.complete && !point.runs.empty();
      points.push_back(std::move(point));
    }
  return points;
}

// The points pooled and fitted in parallel (each fit is seeded by itself, so the results do not
// depend on the threads); an incomplete point is left unpooled. The missing runs go to *missing.
std::vector<PooledPoint> pool_points(const SweepDef& def, const std::vector<PlannedRun>& runs,
                                     const JobFailures& failed, int threads, std::vector<std::string>* missing) {
  const std::vector<PointRuns> point_list = point_runs(def, runs, failed, missing);
  std::vector<PooledPoint> points(point_list.size());
  std::vector<std::exception_ptr> errors(point_list.size());
  Jobs jobs;
  for (size_t k = 0; k < point_list.size(); ++k) {
    points[k].series = point_list[k].series, points[k].value = point_list[k].value;
    if (point_list[k].complete) jobs.todo.push_back(k);
  }
  jobs.execute = [&](size_t k) {
    try {
      points[k].pooled = pool(point_list[k].runs, def.bootstrap);
    } catch (...) {
      errors[k] = std::current_exception();  // rethrown below, as it was thrown
    }
    return std::string();
  };
  run_on_threads(jobs, worker_threads(threads, points.size()));
  for (const std::exception_ptr& error : errors)
    if (error) std::rethrow_exception(error);
  return points;
}

}  // namespace

// ---------------------------------------------------------------- parsing (public)

SweepDef load_sweep(const std::string& path) {
  SweepDef def;
  def.source = path;
  for (const auto& [key, node] : parse_sweep_file(path)) {
    const std::string k(key.str());
    if (k == "sweep") {
      read_sweep_table(node, path, &def);
    } else if (k == "series") {
      const auto* array = node.as_array();
      if (!array) throw ConfigError(at(path, node) + ": series must be written [[series]]");
      for (const auto& item : *array) def.series.push_back(read_series(item, path));
    } else {
      throw ConfigError(at(path, node) + ": unknown key '" + k + "' (expected [sweep] and [[series]])");
    }
  }
  if (def.series.empty()) throw ConfigError(path + ": no [[series]]");
  if (def.title.empty()) def.title = fs::path(path).stem().string();
  return def;
}

// ---------------------------------------------------------------- run_sweep

int seeds_per_point(const SweepDef& def, const SweepOptions& options) {
  return options.seeds > 0 ? options.seeds : def.seeds;
}

void check_sweep(const SweepDef& def, const SweepOptions& options) { (void)plan(def, options); }

int run_sweep(const SweepDef& def, const SweepOptions& options) {
  SweepTally tally;
  tally.start = std::chrono::steady_clock::now();
  // Plan: every config checked before any folder is made.
  const std::vector<PlannedRun> runs = plan_or_withdraw_report(def, options);
  const std::vector<size_t> todo = runs_to_do(runs, options);
  const int threads = worker_threads(options.threads, todo.size());
  // The runs in flight together need memory each: the largest `threads` of them at once (an MPI
  // worker runs one at a time, on a machine of its own).
  {
    std::vector<const Config*> configs;
    for (size_t k : todo) configs.push_back(&runs[k].config);
    if (mpi_size() == 1) check_memory(configs, threads, options.allow_large, def.source);
  }
  prepare_output_dir(options.out_dir);
  remove_output(options.out_dir, "report.md");
  tally.workers = workers_text(threads);
  if (mpi_rank() == 0) {
    std::printf("sweep %s: %zu runs, %zu to run now on %s (the others are done or shared)\n", def.title.c_str(),
                runs.size(), todo.size(), tally.workers.c_str());
    std::fflush(stdout);
  }
  // Dispatch.
  const std::optional<Dispatched> dispatched = dispatch(def, runs, todo, options, threads);
  if (!dispatched) return 0;  // an MPI worker: its runs are written; rank 0 pools and reports
  // Pooling reads the runs and writes each table whole (write_file_atomic), report.md last: a
  // signal from here on may end the process at once (app/cli/common.cpp), as in a run's set-up.
  g_run_setting_up.store(true, std::memory_order_relaxed);
  if (interrupted(options)) {
    size_t complete = 0;
    std::set<std::string> dirs;
    for (const PlannedRun& r : runs)
      if (dirs.insert(r.dir).second) complete += finished(r);
    std::printf(
        "sweep %s interrupted: %zu of %zu runs complete (their summary.json says so; %zu ended early or never "
        "started), %zu of %zu points complete%s%s%s, in %s/runs/; no report written. The same command continues: "
        "it runs only what is not complete\n",
        def.title.c_str(), complete, dirs.size(), dispatched->interrupted, dispatched->points_finished,
        dispatched->points, dispatched->finished_points.empty() ? "" : " (", dispatched->finished_points.c_str(),
        dispatched->finished_points.empty() ? "" : ")", options.out_dir.c_str());
    return static_cast<int>(dirs.size() - complete);
  }
  // Pool.
  const std::vector<PooledPoint> points = pool_points(def, runs, dispatched->failed, options.threads, &tally.missing);
  // Report.
  std::set<std::string> distinct;
  for (const PlannedRun& r : runs) distinct.insert(r.dir);
  tally.runs = runs.size(), tally.distinct = distinct.size(), tally.run_now = todo.size();
  for (const auto& [k, message] : dispatched->failed) tally.failed.emplace_back(runs[k].dir, message);
  tally.lost = dispatched->lost;
  write_sweep_outputs(def, options, points, tally);
  std::printf("sweep %s: %zu failed and %zu missing runs; report in %s/report.md\n", def.title.c_str(),
              tally.failed.size(), tally.missing.size(), options.out_dir.c_str());
  return static_cast<int>(tally.failed.size() + tally.missing.size());
}

}  // namespace fragsim
