// SPDX-License-Identifier: GPL-3.0-or-later
// Sweeps (app/lib/sweep.h): a tiny sweep end to end, resume, and identical numbers across thread counts.
#include "app/lib/sweep.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "app/lib/build_info.h"
#include "app/lib/config.h"

namespace fragsim {
namespace {

namespace fs = std::filesystem;

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string write_sweep(const std::string& dir) {
  fs::create_directories(dir);
  const std::string path = dir + "/tiny.toml";
  std::ofstream out(path);
  out << "[sweep]\ntitle = \"tiny\"\nscene = \"explosion\"\nseeds = 2\nbootstrap = 20\n"
         "set = [\"solid.diameter=16\", \"run.t_max=0.003\"]\n\n"
         "[[series]]\nname = \"t_eps\"\nvary = \"breaking.t_eps\"\nvalues = [0.02, 0.04]\npaper_beta = [2.4, 2.0]\n";
  return path;
}

// A fresh folder DIR (under the temporary directory) holding DIR/NAME.toml with the given text;
// returns the file's path.
std::string fresh_sweep_file(const std::string& name, const std::string& text) {
  const std::string dir = fs::temp_directory_path().string() + "/fragsim_test_sweep_" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string path = dir + "/" + name + ".toml";
  std::ofstream(path) << text;
  return path;
}

// A sweep file of one point run into DIR/out (DIR from fresh_sweep_file): results.csv's header
// and first row, and the report.
struct OnePointSweep {
  std::string dir, header, row, report;
};
OnePointSweep run_one_point_sweep(const std::string& name, const std::string& text) {
  const std::string path = fresh_sweep_file(name, text);
  OnePointSweep r;
  r.dir = fs::path(path).parent_path().string();
  SweepOptions o;
  o.out_dir = r.dir + "/out";
  EXPECT_EQ(run_sweep(load_sweep(path), o), 0);
  std::istringstream rows(read(o.out_dir + "/results.csv"));
  std::getline(rows, r.header);
  std::getline(rows, r.row);
  r.report = read(o.out_dir + "/report.md");
  return r;
}

TEST(Sweep, RunsResumesAndIsThreadCountIndependent) {
  const std::string dir = fs::temp_directory_path().string() + "/fragsim_test_sweep";
  fs::remove_all(dir);
  const SweepDef def = load_sweep(write_sweep(dir));
  ASSERT_EQ(def.series.size(), 1u);
  SweepOptions one;
  one.out_dir = dir + "/one";
  one.threads = 1;
  EXPECT_EQ(run_sweep(def, one), 0);
  const std::string results = read(one.out_dir + "/results.csv");
  // Header + one row per value.
  EXPECT_EQ(std::count(results.begin(), results.end(), '\n'), 3);
  const std::string report = read(one.out_dir + "/report.md");
  EXPECT_NE(report.find("| t_eps | 0.02 | 2 |"), std::string::npos) << report;
  EXPECT_NE(report.find("| t_eps | 0.04 | 2 |"), std::string::npos) << report;
  // The p(s/l) trend of each point, decreasing or where it rises.
  EXPECT_NE(report.find("## p(s/l)"), std::string::npos) << report;
  for (const char* point : {"- t_eps, breaking.t_eps = 0.02: ", "- t_eps, breaking.t_eps = 0.04: "}) {
    const size_t at = report.find(point);
    ASSERT_NE(at, std::string::npos) << point << "\n" << report;
    const std::string line = report.substr(at, report.find('\n', at) - at);
    EXPECT_TRUE(line.find("decreasing within two standard errors") != std::string::npos ||
                line.find(" rises to ") != std::string::npos)
        << line;
  }
  // The report names the build that made its runs, as each run's summary.json records it.
  const std::string build = std::string(FRAGSIM_VERSION) + ", commit " + build_commit();
  EXPECT_NE(report.find("Made by: fragsim " + build + " (4 runs)."), std::string::npos) << report;
  EXPECT_NE(report.find("4 runs (4 distinct; 4 run by this command, on 1 thread)"), std::string::npos) << report;
  EXPECT_EQ(report.find("different builds"), std::string::npos) << report;
  {
    std::ifstream in(one.out_dir + "/runs/s0_v1_seed2/summary.json");
    const auto summary = nlohmann::json::parse(in);
    EXPECT_EQ(summary.value("fragsim_commit", std::string()), build_commit());
    EXPECT_EQ(summary.value("fragsim_version", std::string()), FRAGSIM_VERSION);
  }
  // runs_at_t_max counts the point's runs whose summary.json says they ended at run.t_max.
  {
    std::istringstream rows(results);
    std::string header, row;
    std::getline(rows, header);
    const auto columns = [](const std::string& line) {
      std::vector<std::string> out;
      std::string cell;
      bool quoted = false;
      for (char c : line) {
        if (c == '"')
          quoted = !quoted;
        else if (c == ',' && !quoted)
          out.push_back(cell), cell.clear();
        else
          cell += c;
      }
      out.push_back(cell);
      return out;
    };
    const auto names = columns(header);
    const size_t at = std::find(names.begin(), names.end(), "runs_at_t_max") - names.begin();
    ASSERT_LT(at, names.size());
    for (int v = 0; v < 2 && std::getline(rows, row); ++v) {
      int expected = 0;
      for (int seed = 1; seed <= 2; ++seed) {
        std::ifstream in(one.out_dir + "/runs/s0_v" + std::to_string(v) + "_seed" + std::to_string(seed) +
                         "/summary.json");
        expected += nlohmann::json::parse(in).value("stop_reason", std::string()) == "t_max";
      }
      EXPECT_EQ(columns(row)[at], std::to_string(expected)) << row;
    }
  }

  // Two threads: the same numbers.
  SweepOptions two = one;
  two.out_dir = dir + "/two";
  two.threads = 2;
  EXPECT_EQ(run_sweep(def, two), 0);
  EXPECT_EQ(read(two.out_dir + "/results.csv"), results);

  // Resume: a run whose summary is gone is run again, the others are kept; same numbers.
  const std::string kept = one.out_dir + "/runs/s0_v0_seed1/summary.json";
  const auto kept_time = fs::last_write_time(kept);
  fs::remove(one.out_dir + "/runs/s0_v1_seed2/summary.json");
  EXPECT_EQ(run_sweep(def, one), 0);
  EXPECT_TRUE(fs::exists(one.out_dir + "/runs/s0_v1_seed2/summary.json"));
  EXPECT_EQ(fs::last_write_time(kept), kept_time);
  EXPECT_EQ(read(one.out_dir + "/results.csv"), results);

  // A finished run from another build (here: one made before runs recorded their commit) is
  // reused, and the report says that its runs come from two builds.
  {
    const std::string path = two.out_dir + "/runs/s0_v0_seed2/summary.json";
    std::ifstream in(path);
    auto summary = nlohmann::ordered_json::parse(in);
    in.close();
    summary.erase("fragsim_commit");
    summary.erase("fragsim_version");
    std::ofstream(path) << summary.dump(2) << "\n";
  }
  EXPECT_EQ(run_sweep(def, two), 0);
  const std::string mixed = read(two.out_dir + "/report.md");
  EXPECT_NE(mixed.find("fragsim " + build + " (3 runs)"), std::string::npos) << mixed;
  EXPECT_NE(mixed.find("build not recorded (1 run)"), std::string::npos) << mixed;
  EXPECT_NE(mixed.find("The pooled runs come from different builds"), std::string::npos) << mixed;
  EXPECT_EQ(read(two.out_dir + "/results.csv"), results);
  fs::remove_all(dir);
}

// Table 2 shares its t_eps = 3 %, t_theta = 4 deg point between its two series; a shared point
// is run once, and the report's run time counts each distinct run once.
TEST(Sweep, APointSharedByTwoSeriesIsRunAndTimedOnce) {
  const std::string path =
      fresh_sweep_file("shared",
                       "[sweep]\ntitle = \"shared\"\nscene = \"explosion\"\nseeds = 2\nbootstrap = 20\n"
                       "set = [\"solid.diameter=16\", \"run.t_max=0.002\"]\n\n"
                       "[[series]]\nname = \"a\"\nvary = \"breaking.t_eps\"\nvalues = [0.02, 0.04]\n\n"
                       "[[series]]\nname = \"b\"\nvary = \"breaking.t_eps\"\nvalues = [0.02]\n");
  const std::string dir = fs::path(path).parent_path().string();
  SweepOptions o;
  o.out_dir = dir + "/out";
  o.threads = 2;
  EXPECT_EQ(run_sweep(load_sweep(path), o), 0);
  const std::string report = read(o.out_dir + "/report.md");
  EXPECT_NE(report.find("6 runs (4 distinct; 4 run by this command, on 2 threads)"), std::string::npos) << report;
  EXPECT_NE(report.find(" (4 runs)."), std::string::npos) << report;
  EXPECT_FALSE(fs::exists(o.out_dir + "/runs/s1_v0_seed1"));
  double distinct_seconds = 0;
  for (const char* run : {"s0_v0_seed1", "s0_v0_seed2", "s0_v1_seed1", "s0_v1_seed2"}) {
    std::ifstream in(o.out_dir + "/runs/" + run + "/summary.json");
    distinct_seconds += nlohmann::json::parse(in).value("wall_s", 0.0);
  }
  const std::string tag = "distinct pooled runs' own wall times add up to ";
  const size_t at = report.find(tag);
  ASSERT_NE(at, std::string::npos) << report;
  // Printed to 0.1 s.
  EXPECT_NEAR(std::stod(report.substr(at + tag.size())), distinct_seconds, 0.051) << report;
  fs::remove_all(dir);
}

// A point whose fragments allow no fit (breaking off: one fragment, the whole disc) leaves the fit
// cells of results.csv empty rather than 0, and the report shows "-".
TEST(Sweep, AnUndefinedFitLeavesItsCellsEmpty) {
  const OnePointSweep sweep =
      run_one_point_sweep("nofit",
                          "[sweep]\ntitle = \"nofit\"\nscene = \"explosion\"\nseeds = 1\nbootstrap = 20\n"
                          "set = [\"solid.diameter=8\", \"run.t_max=1e-4\", \"breaking.enabled=false\"]\n\n"
                          "[[series]]\nname = \"a\"\nvary = \"breaking.t_eps\"\nvalues = [0.03]\n");
  // series,name,key,value,runs,fragments,singles, then the fit cells up to p0.
  EXPECT_NE(sweep.row.find("0,\"a\",breaking.t_eps,0.03,1,1,0,,,,,,,,,,,,"), std::string::npos) << sweep.header << "\n"
                                                                                                << sweep.row;
  EXPECT_NE(sweep.report.find("| a | 0.03 | 1 | 1 | 0 | - |"), std::string::npos);
  fs::remove_all(sweep.dir);
}

// sweep.bootstrap = 0: the exponent has no uncertainty, so results.csv leaves beta_mle_err empty
// (never 0), the table says "(no bootstrap)" and the comparison with the paper has no count of
// standard errors.
TEST(Sweep, WithoutABootstrapTheExponentHasNoUncertainty) {
  const OnePointSweep sweep =
      run_one_point_sweep("noboot",
                          "[sweep]\ntitle = \"noboot\"\nscene = \"explosion\"\nseeds = 1\nbootstrap = 0\n"
                          "set = [\"solid.diameter=16\", \"run.t_max=0.003\"]\n\n"
                          "[[series]]\nname = \"a\"\nvary = \"breaking.t_eps\"\nvalues = [0.02]\npaper_beta = [9.5]\n");
  const std::string& header = sweep.header;
  const std::string& row = sweep.row;
  ASSERT_EQ(header.rfind("series,name,key,value,runs,fragments,singles,beta_mle,beta_mle_err,xmin_g,", 0), 0u)
      << header;
  // Split the row: beta_mle (cell 7) is a number, beta_mle_err (cell 8) is empty.
  std::vector<std::string> cells;
  std::string cell;
  for (std::istringstream in(row); std::getline(in, cell, ',');) cells.push_back(cell);
  ASSERT_GT(cells.size(), 9u) << row;
  EXPECT_FALSE(cells[7].empty()) << row;
  EXPECT_TRUE(cells[8].empty()) << row;
  const std::string& report = sweep.report;
  EXPECT_NE(report.find(" (no bootstrap) |"), std::string::npos) << report;
  EXPECT_EQ(report.find("± 0.00"), std::string::npos) << report;
  // The paper is judged by beta_large, which this small run has too few fragments for: said so,
  // with beta_mle beside it, no uncertainty.
  EXPECT_NE(report.find("beta_large could not be fitted"), std::string::npos) << report;
  EXPECT_NE(report.find("not judged (beta_mle = "), std::string::npos) << report;
  EXPECT_NE(report.find(", the paper's 9.50)."), std::string::npos) << report;
  EXPECT_NE(report.find("without an uncertainty (sweep.bootstrap = 0"), std::string::npos) << report;
  fs::remove_all(sweep.dir);
}

// A pooled point's beta_mle_err is the bootstrap by runs from 8 runs on, else by fragments
// (sweep_report.cpp, kMinRunsForRunBootstrap); results.csv says which and gives both, the report too;
// one run has no bootstrap by runs.
TEST(Sweep, PooledErrorResamplesRunsFromEightRunsOn) {
  for (const int seeds : {1, 7, 8}) {
    const OnePointSweep sweep = run_one_point_sweep(
        "byruns", "[sweep]\ntitle = \"byruns\"\nscene = \"explosion\"\nseeds = " + std::to_string(seeds) +
                      "\nbootstrap = 50\nset = [\"solid.diameter=16\", \"run.t_max=0.003\"]\n\n"
                      "[[series]]\nname = \"a\"\nvary = \"breaking.t_eps\"\nvalues = [0.03]\n");
    std::map<std::string, std::string> cell;
    {
      std::istringstream names(sweep.header), values(sweep.row);
      std::string name, value;
      while (std::getline(names, name, ',') && std::getline(values, value, ',')) cell[name] = value;
    }
    ASSERT_EQ(cell.count("beta_mle_err_fragments"), 1u) << sweep.header << "\n" << sweep.row;
    ASSERT_EQ(cell["runs"], std::to_string(seeds));
    ASSERT_FALSE(cell["beta_mle_err_fragments"].empty()) << sweep.row;
    if (seeds == 1) {
      // One run: nothing to resample between runs, so no bootstrap by runs (empty, never 0).
      EXPECT_TRUE(cell["beta_mle_err_runs"].empty()) << sweep.row;
      EXPECT_EQ(cell["beta_mle_err_by"], "fragments");
      EXPECT_NE(sweep.report.find("| - / "), std::string::npos) << sweep.report;
      fs::remove_all(sweep.dir);
      continue;
    }
    ASSERT_FALSE(cell["beta_mle_err_runs"].empty()) << sweep.row;
    // Two different bootstraps of the same fit (a tie would make the check below vacuous).
    EXPECT_NE(cell["beta_mle_err_runs"], cell["beta_mle_err_fragments"]);
    const std::string by = seeds >= 8 ? "runs" : "fragments";
    EXPECT_EQ(cell["beta_mle_err_by"], by);
    EXPECT_EQ(cell["beta_mle_err"], cell["beta_mle_err_" + by]);
    EXPECT_NE(sweep.report.find("bootstrap by runs / by fragments"), std::string::npos);
    fs::remove_all(sweep.dir);
  }
}

TEST(Sweep, BadFilesNameTheProblem) {
  const std::string dir = fs::temp_directory_path().string() + "/fragsim_test_sweep_bad";
  fs::create_directories(dir);
  auto error_of = [&](const std::string& text) {
    const std::string path = dir + "/bad.toml";
    std::ofstream(path) << text;
    try {
      load_sweep(path);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error_of("[sweep]\nseed = 3\n").find("bad.toml:2"), std::string::npos);
  EXPECT_NE(error_of("[sweep]\nseeds = 0\n[[series]]\nvary=\"a.b\"\nvalues=[1]\n").find("sweep.seeds"),
            std::string::npos);
  EXPECT_NE(error_of("[sweep]\n").find("no [[series]]"), std::string::npos);
  EXPECT_NE(error_of("[[series]]\nvary = \"breaking.t_eps\"\n").find("values"), std::string::npos);
  EXPECT_NE(error_of("[[series]]\nvary = \"a.b\"\nvalues = [1, 2]\npaper_beta = [1]\n").find("paper_beta"),
            std::string::npos);
  // A bad key in a series' overrides is caught before anything runs.
  const std::string path = dir + "/badkey.toml";
  std::ofstream(path) << "[[series]]\nvary = \"breaking.t_epsilon\"\nvalues = [0.01]\n";
  SweepOptions o;
  o.out_dir = dir + "/out";
  EXPECT_THROW(run_sweep(load_sweep(path), o), ConfigError);
  EXPECT_FALSE(fs::exists(dir + "/out/report.md"));
  // Each refusal names where the fault is: the file's [sweep] set, the command's --set, or a
  // --set of the key a series varies; none of them makes the output folder.
  auto refusal = [&](const std::string& text, const std::vector<std::string>& sets) {
    const std::string file = dir + "/refused.toml";
    std::ofstream(file) << text;
    SweepOptions r;
    r.out_dir = dir + "/refused_out";
    r.sets = sets;
    try {
      run_sweep(load_sweep(file), r);
    } catch (const ConfigError& e) {
      EXPECT_FALSE(fs::exists(r.out_dir));
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const std::string series = "[[series]]\nname = \"thresholds\"\nvary = \"breaking.t_eps\"\nvalues = [0.01]\n";
  EXPECT_NE(
      refusal("[sweep]\nset = [\"run.tmax=1\"]\n" + series, {}).find("refused.toml: [sweep] set: --set run.tmax=1"),
      std::string::npos);
  EXPECT_NE(refusal(series, {"solid.colour=1"}).find("refused.toml: the command's --set: --set solid.colour=1"),
            std::string::npos);
  EXPECT_NE(refusal(series, {"breaking.t_eps=0.02"})
                .find("--set breaking.t_eps=0.02: series 'thresholds' varies breaking.t_eps"),
            std::string::npos);
  EXPECT_NE(refusal(series, {"solid.seed=4"}).find("use --seeds"), std::string::npos);
  // A --set of a key a series sets itself would make it the same as another series.
  EXPECT_NE(refusal("[[series]]\nname = \"all\"\nset = [\"breaking.mode=all\"]\nvary = \"breaking.t_eps\"\n"
                    "values = [0.01]\n",
                    {"breaking.mode=stretch"})
                .find("--set breaking.mode=stretch: series 'all' sets breaking.mode=all itself"),
            std::string::npos);
  // Checks across keys wait for each series' own values: the base scene's uniaxial.layer (1 cm)
  // leaves nothing between the layers of a 2 cm block, but every series sets a thinner one.
  {
    const std::string file = dir + "/cross.toml";
    std::ofstream(file) << "[sweep]\nscene = \"uniaxial\"\nseeds = 1\n"
                           "[[series]]\nvary = \"uniaxial.layer\"\nvalues = [0.3, 0.4]\n";
    SweepOptions merge;
    merge.out_dir = dir + "/cross_out";
    merge.sets = {"solid.height=2", "solid.cell=0.5"};
    merge.merge = true;  // plan and report only: nothing runs
    EXPECT_NO_THROW(run_sweep(load_sweep(file), merge));
    merge.sets.push_back("uniaxial.layer=1.0");  // now varied and set: refused
    EXPECT_THROW(run_sweep(load_sweep(file), merge), ConfigError);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace fragsim
