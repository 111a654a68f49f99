// SPDX-License-Identifier: GPL-3.0-or-later
// Headless runs (app/run.h): the blow-up guard, checkpoints and resume, interrupts.
#include "app/lib/run.h"

#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/lib/checkpoint.h"
#include "app/lib/config.h"
#include "app/lib/output.h"
#include "app/lib/run_rules.h"
#include "app/lib/statistics.h"
#include "sim/lattice.h"
#include "sim/scene.h"

namespace fragsim {
namespace {

namespace fs = std::filesystem;

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string temp(const std::string& name) {
  const std::string dir = fs::temp_directory_path().string() + "/fragsim_test_run_" + name;
  fs::remove_all(dir);
  return dir;
}

// summary.json's fit figures are those of the run's own fragments: refitting fragments.csv's
// masses of 2+ polygons with the same bootstrap (200 resamples, seed 1) gives beta_mle,
// beta_mle_err and beta_mle_half68 to the last bit; the half-range is that of a spread about
// normal here (within a factor 1.5 of the standard deviation, statistics.h heavy_tailed).
TEST(Run, SummaryGivesTheFitOfItsFragments) {
  const Config c = load_config(resolve_scene_path("explosion"), {"solid.diameter=16", "run.t_max=0.003"});
  RunOptions o;
  o.out_dir = temp("summary_fit");
  run_headless(c, o);
  const auto f = nlohmann::json::parse(read(o.out_dir + "/summary.json"))["fragments"];
  std::vector<double> masses;
  std::vector<int> polygons;
  std::istringstream rows(read(o.out_dir + "/fragments.csv"));
  std::string line, cell;
  std::getline(rows, line);
  ASSERT_EQ(line.rfind("id,polygons,mass_g,", 0), 0u) << line;
  while (std::getline(rows, line)) {
    std::istringstream cells(line);
    std::getline(cells, cell, ',');
    std::getline(cells, cell, ',');
    polygons.push_back(std::stoi(cell));
    std::getline(cells, cell, ',');
    masses.push_back(std::stod(cell));
  }
  const FragmentAnalysis a = analyse_fragments(masses, polygons, 200);
  ASSERT_TRUE(a.mle.valid);
  ASSERT_GT(a.mle.bootstrap, 1);
  EXPECT_EQ(f["beta_mle"].get<double>(), a.mle.beta);
  EXPECT_EQ(f["beta_mle_err"].get<double>(), a.mle.beta_err);
  EXPECT_EQ(f["beta_mle_half68"].get<double>(), a.mle.beta_half68);
  EXPECT_GT(a.mle.beta_half68, a.mle.beta_err / 1.5);
  EXPECT_LT(a.mle.beta_half68, a.mle.beta_err * 1.5);
  fs::remove_all(o.out_dir);
}

// A 10x time step (omega*dt ~ 1.2, far beyond the Gear limit) blows up; the guard stops the
// run with the step, time and polygon, leaves a checkpoint of the last good state and a
// summary that says the run is not complete.
TEST(Run, BlowUpIsCaughtWithCheckpoint) {
  const Config c = load_config(resolve_scene_path("explosion"),
                               {"solid.diameter=16", "run.dt=1e-5", "run.t_max=0.02", "breaking.enabled=false"});
  RunOptions o;
  o.out_dir = temp("blowup");
  o.allow_unstable_dt = true;
  try {
    run_headless(c, o);
    FAIL() << "no blow-up detected";
  } catch (const BlowUpError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("blew up at step"), std::string::npos) << m;
    EXPECT_NE(m.find("polygon"), std::string::npos) << m;
    EXPECT_NE(m.find("checkpoint.bin"), std::string::npos) << m;
  }
  const auto summary = nlohmann::json::parse(read(o.out_dir + "/summary.json"));
  EXPECT_FALSE(summary["complete"].get<bool>());
  const Checkpoint good = read_checkpoint(o.out_dir + "/" + kCheckpointFile);
  for (double v : good.state.x[0]) ASSERT_TRUE(std::isfinite(v));
  EXPECT_GT(good.state.step, 0);
  fs::remove_all(o.out_dir);
}

// The blow-up guard's every-step test names the first polygon whose position or angle is not a
// number or infinite, and passes a state of finite values however large (a running sum of them,
// as it once was, overflowed to infinity for positions near 1e308).
TEST(Run, NonFiniteStateNamesTheFirstBadPolygon) {
  LatticeDef lattice;
  lattice.diameter = 8;
  const Model model = build_model(build_lattice(lattice), 5.0, 5e9, 1e10, lattice.cell);
  World world(model, PhysicsDef{}, 1);
  world.initialize();
  EXPECT_EQ(non_finite_state(world), "");
  const int n = model.polygon_count;
  ASSERT_GT(n, 20);
  struct Case {
    int coordinate, polygon;
    double value;
    std::string expected;
  };
  const std::string bad = " has a non-finite position or angle";
  for (const Case& c :
       {Case{0, 17, NAN, "polygon 17" + bad}, Case{1, n - 1, INFINITY, "polygon " + std::to_string(n - 1) + bad},
        Case{2, 0, -INFINITY, "polygon 0" + bad}, Case{0, 3, 1e308, ""}, Case{2, n - 2, -1e308, ""},
        Case{1, 9, NAN, "polygon 9" + bad}}) {
    State state = world.state();
    std::vector<double>& a = c.coordinate == 0 ? state.x[0] : c.coordinate == 1 ? state.y[0] : state.phi[0];
    a[c.polygon] = c.value;
    if (c.value == 1e308) a[c.polygon + 1] = 1e308;             // and a neighbour: their sum is infinite
    if (c.polygon == 9) state.x[0][2] = state.y[0][2] = 1e308;  // an earlier polygon's x + y is infinite
    if (c.polygon == 9) state.phi[0][15] = NAN;                 // and a later bad one: the first is named
    World w(model, PhysicsDef{}, 1);
    w.restore(state, world.counters());
    EXPECT_EQ(non_finite_state(w), c.expected) << c.value << " at polygon " << c.polygon;
  }
}

// The time step a user asks for is refused when clearly unstable, with the estimate.
TEST(Run, UnstableStepIsRefused) {
  const Config c = load_config(resolve_scene_path("explosion"), {"solid.diameter=16", "run.dt=1e-5"});
  RunOptions o;
  o.out_dir = temp("refused");
  try {
    run_headless(c, o);
    FAIL() << "dt = 1e-5 s was accepted";
  } catch (const StabilityError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("run.dt = 1e-05"), std::string::npos) << m;
    EXPECT_NE(m.find("omega*dt"), std::string::npos) << m;
    // The suggested step is the largest (to 3 digits) at which even the upper bound of omega*dt
    // is within the Gear limit: accepted without a warning, and at least the paper's 1e-6 s
    // (which this scene runs with by default).
    const std::string tag = "use run.dt <= ";
    ASSERT_NE(m.find(tag), std::string::npos) << m;
    const double suggested = std::stod(m.substr(m.find(tag) + tag.size()));
    EXPECT_GE(suggested, 1e-6) << m;
    SceneDef def = c.scene;
    def.physics.dt = suggested;
    const double upper = build_scene(def).world->stability().upper_omega_dt();
    EXPECT_LE(upper, kGearStableOmegaDt) << m;
    EXPECT_GT(upper, 0.99 * kGearStableOmegaDt) << m;
  }
  EXPECT_FALSE(fs::exists(o.out_dir)) << "the refused run left the folder it made";
  fs::remove_all(o.out_dir);
}

// An interrupt ends the run after the current step with "complete": false and a checkpoint;
// resuming from it gives the same outputs as an uninterrupted run (timing fields aside).
TEST(Run, InterruptThenResumeIsBitIdentical) {
  const std::vector<std::string> sets = {"solid.diameter=16", "run.t_max=3e-3"};
  const Config c = load_config(resolve_scene_path("explosion"), sets);
  RunOptions whole;
  whole.out_dir = temp("whole");
  run_headless(c, whole);

  // Interrupt at the 400th step, from the frame hook (as a signal handler would set the flag).
  volatile std::sig_atomic_t flag = 0;
  RunOptions cut;
  cut.out_dir = temp("cut");
  cut.interrupt = &flag;
  RunHooks hooks;
  hooks.every = 400;
  hooks.on_frame = [&flag](const World& w) {
    if (w.state().step == 400) flag = 1;
  };
  const RunResult r = run_headless(c, cut, hooks);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.stop_reason, StopReason::kInterrupted);
  EXPECT_EQ(r.steps, 400);
  EXPECT_FALSE(nlohmann::json::parse(read(cut.out_dir + "/summary.json"))["complete"].get<bool>());

  const Checkpoint checkpoint = read_checkpoint(cut.out_dir + "/" + kCheckpointFile);
  EXPECT_EQ(checkpoint.state.step, 400);
  Config again = parse_config(checkpoint.config_toml, "checkpoint");
  again.name = checkpoint.scene_name;
  RunOptions resumed;
  resumed.out_dir = cut.out_dir;
  const RunResult r2 = run_headless(again, resumed, {}, &checkpoint);
  EXPECT_TRUE(r2.complete);
  for (const char* f : {"series.csv", "breaks.csv", "fragments.csv", "histogram.csv", "broken_fraction.csv",
                        "beams.csv", "config.toml"})
    EXPECT_EQ(read(whole.out_dir + "/" + f), read(cut.out_dir + "/" + f)) << f;
  auto a = nlohmann::json::parse(read(whole.out_dir + "/summary.json"));
  auto b = nlohmann::json::parse(read(cut.out_dir + "/summary.json"));
  for (const char* k : {"wall_s", "build_s", "polygon_steps_per_s", "profile_s"}) a.erase(k), b.erase(k);
  EXPECT_EQ(a, b);
  fs::remove_all(whole.out_dir);
  fs::remove_all(cut.out_dir);
}

TEST(Run, CorruptCheckpointIsAnError) {
  const std::string dir = temp("corrupt");
  fs::create_directories(dir);
  std::ofstream(dir + "/checkpoint.bin") << "FRAGCKP1 but then garbage";
  EXPECT_THROW(read_checkpoint(dir + "/checkpoint.bin"), OutputError);
  std::ofstream(dir + "/other.bin") << "not a checkpoint at all";
  EXPECT_THROW(read_checkpoint(dir + "/other.bin"), OutputError);
  EXPECT_THROW(read_checkpoint(dir + "/missing.bin"), OutputError);
  fs::remove_all(dir);
}

// run.quiet_time counted in steps (run.h quiet_steps_for): the paper's 3e-4 s at its 1e-6 s is
// 300 steps exactly although 3e-4 / 1e-6 is not 300 in floating point; a ratio that is not whole
// rounds up (3e-4 / 7e-7 = 428.57: 429 steps); run.quiet_steps, where set, replaces the time.
TEST(Run, QuietTimeIsCountedInWholeSteps) {
  RunDef run;  // defaults: quiet_time 3e-4 s, quiet_steps 0 (unset)
  EXPECT_EQ(quiet_steps_for(run, 1e-6), 300);
  EXPECT_EQ(quiet_steps_for(run, 5e-7), 600);
  EXPECT_EQ(quiet_steps_for(run, 7e-7), 429);
  EXPECT_EQ(quiet_steps_for(run, 1e-3), 1);  // a span shorter than a step: one quiet step
  run.quiet_steps = 300;
  EXPECT_EQ(quiet_steps_for(run, 5e-7), 300);
  run.quiet_steps = 0;
  run.quiet_time = 1e300;  // beyond any run: never
  EXPECT_EQ(quiet_steps_for(run, 1e-6), std::numeric_limits<int64_t>::max());
}

// The stop rule in time hardly moves when dt halves. A 16 cm disc (about 180 polygons) under
// both contact laws, dt = 1e-6 s and 5e-7 s, with a gentle explosion (E0 = 1e8 erg): its beams
// break within the first ~0.6 ms, where the trajectory is converged in dt (Gear is 5th order),
// so the last break moves by less than a step and the stop time with it; 5 us (5 steps of 1e-6
// s) is the tolerance. At the paper's E0 the breaking is chaotic: single runs' last breaks move
// by hundreds of us either way when dt halves (seeds 1-8, measured), which says nothing about
// the rule, so the test does not use it. The same runs with run.quiet_steps = 300 are the
// control: their quiet span halves, 300 us to 150 us, so their stops must move by over 100 us.
TEST(Run, StopTimeHardlyMovesWhenDtHalves) {
  const double tolerance = 5e-6;  // s
  for (const char* law : {"paper", "potential"}) {
    auto stop_time = [&](const char* dt, bool step_count) {
      std::vector<std::string> sets = {"solid.diameter=16", "explosion.energy=1e8", std::string("contacts.law=") + law,
                                       std::string("run.dt=") + dt};
      if (step_count) sets.push_back("run.quiet_steps=300");
      RunOptions o;
      o.out_dir = temp(std::string("dt_halves_") + law);
      o.bootstrap = 0;
      const RunResult r = run_headless(load_config(resolve_scene_path("explosion"), sets), o);
      fs::remove_all(o.out_dir);
      EXPECT_EQ(r.stop_reason, StopReason::kQuietSteps) << law << " dt " << dt;
      return r.sim_time_s;
    };
    const double full = stop_time("1e-6", false), half = stop_time("5e-7", false);
    EXPECT_NEAR(half, full, tolerance) << law;
    const double full_steps = stop_time("1e-6", true), half_steps = stop_time("5e-7", true);
    EXPECT_EQ(full_steps, full) << law << ": 300 steps of 1e-6 s are run.quiet_time";
    EXPECT_GT(std::abs(half_steps - full_steps), 100e-6) << law << ": the control";
  }
}

}  // namespace
}  // namespace fragsim
