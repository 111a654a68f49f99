// SPDX-License-Identifier: GPL-3.0-or-later
// Stepping benchmark (performance issue): polygon-steps per second on named scenes with a
// per-phase profile and peak memory, scaling from 10^3 to 10^6 polygons, one against two
// threads, and Box2D 2.4.1 as a speed baseline on the same polygons. Prints a table with the
// targets beside the figures and writes a CSV. Never a test: machines are shared and noisy.
//
//   fragsim_bench [--quick] [--rounds N] [--table2 [SEEDS]] [--csv FILE] [--max-polygons N] [--only NAME]
//                 [--baseline BIN]   (BIN: another fragsim_bench, e.g. built from an earlier commit by
//                                     tests/bench/baseline.sh; its cases run beside ours, round by round)
//   fragsim_bench --scaling-diagnosis [--rounds N]   (where the 1e6 / 1e3 cost ratio comes from)
//   fragsim_bench --clip-pairs [--rounds N]          (the contact kernel alone, ns a pair)
//   fragsim_bench --callgrind        (200 steps of the paper explosion, for valgrind)
//
// Each case runs in a child process (fork), so its peak resident memory (getrusage) is its own.
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <string>
#include <thread>
#include <vector>

#include <box2d/box2d.h>

#include "app/lib/assets.h"
#include "app/lib/run.h"
#include "app/lib/sweep.h"
#include "sim/clip_lanes.h"
#include "sim/contact.h"
#include "sim/random.h"
#include "sim/scene.h"

namespace {

using namespace fragsim;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

struct Result {
  char name[64] = {};
  int polygons = 0;
  int threads = 1;
  long steps = 0;
  double build_s = 0;
  double rate = 0;  // polygon-steps (or body-steps) per second: median block or repeat
  double peak_kb_per_polygon = 0;
  double phase[7] = {};  // share of the step: predict geometry broad contacts beams accumulate correct
};

double disc_diameter_for(double polygons) { return 2 * std::sqrt(polygons * 1.07 * 1.07 / M_PI); }

// Each phase's share of the step, percent.
void set_phases(Result* r, const StepProfile& p) {
  const double parts[7] = {p.predict, p.geometry, p.broad_phase, p.contacts, p.beams, p.accumulate, p.correct};
  for (int k = 0; k < 7; ++k) r->phase[k] = 100 * parts[k] / p.total();
}

// Steps a scene in blocks; rate = polygons * steps / median block time.
Result run_world(const char* name, World& world, long steps, int blocks) {
  Result r;
  std::snprintf(r.name, sizeof r.name, "%s", name);
  r.polygons = world.model().polygon_count;
  r.threads = world.thread_count();
  std::vector<double> per_step;
  for (int b = 0; b < blocks; ++b) {
    const auto t0 = Clock::now();
    for (long s = 0; s < steps / blocks; ++s) world.step();
    per_step.push_back(seconds(t0) / static_cast<double>(steps / blocks));
  }
  std::sort(per_step.begin(), per_step.end());
  r.steps = steps;
  r.rate = r.polygons / per_step[per_step.size() / 2];
  set_phases(&r, world.profile());
  return r;
}

// A "shaken" disc for the scaling cases: every polygon gets a random velocity of ~1 m/s, so the
// work per polygon (contacts, beam strains ~0.4 %) is the same at every size. (The explosion
// itself is no fair scaling case: in a larger disc most polygons are still at rest.)
// Every size is timed over the same simulated window, the first `window` steps from that start:
// the shaken disc's contacts per polygon change as it evolves (at 1e3 polygons 1.5 after 10 steps,
// 1.2 after 1000, 1.9 after 1600; this project's machine, 2026-12-14), so windows of different
// lengths would compare different states. Smaller discs run the window `repeats` times, each from
// the same start (reset, the same velocities, initialize; untimed), and the rate is that of the
// median repeat.
double median(std::vector<double> v) {
  if (v.empty()) return NAN;  // prints as nan: no figure, never a pass
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The shaken start: reset, a random velocity of ~1 m/s for every polygon, initialize. Seed 7 is
// every timed case's; the scaling diagnosis also draws others.
void shake(World& world, uint64_t seed = 7) {
  world.reset();
  Random rng(seed);
  for (int k = 0; k < world.model().polygon_count; ++k)
    world.set_velocity(k, Vec2(200 * (rng.uniform() - 0.5), 200 * (rng.uniform() - 0.5)), 0);
  world.initialize();
}

// Seconds of the median of `repeats` runs of the first `window` steps from the shaken start.
double time_window(World& world, int window, int repeats) {
  std::vector<double> times;
  for (int repeat = 0; repeat < repeats; ++repeat) {
    shake(world);
    const auto s0 = Clock::now();
    for (int s = 0; s < window; ++s) world.step();
    times.push_back(seconds(s0));
  }
  std::sort(times.begin(), times.end());
  return times[times.size() / 2];
}

Scene shaken_disc(double polygons, int threads, double* build_s) {
  SceneDef def;
  def.lattice.diameter = disc_diameter_for(polygons);
  const auto t0 = Clock::now();
  Scene scene = build_scene(def, threads);
  *build_s = seconds(t0);
  return scene;
}

Result disc_case(const char* name, double polygons, int window, int repeats, int threads) {
  Result r;
  Scene scene = shaken_disc(polygons, threads, &r.build_s);
  World& world = *scene.world;
  std::snprintf(r.name, sizeof r.name, "%s", name);
  r.polygons = world.model().polygon_count;
  r.threads = world.thread_count();
  r.steps = static_cast<long>(window) * repeats;
  r.rate = r.polygons * static_cast<double>(window) / time_window(world, window, repeats);
  set_phases(&r, world.profile());  // of the last repeat (initialize clears the profile)
  return r;
}

// The scaling ratio with both discs in one process, their windows alternating (`pairs` times,
// the median ratio): on this project's machine a process's speed can differ from the next one's
// by 1.4x (the same binary and case; the cause is outside the program), so the ratio of two
// separate processes (the disc cases) can be off by that. In one process both discs share the
// process's state; that state still reaches the memory-bound 1e6 disc more than the cached 1e3
// one (three runs of this case: 1.58, 1.39, 1.33; 2026-12-17), so this is a second estimate,
// not a noise-free one. Its `rate` (and the CSV's rate columns) is the ratio, the cost per
// polygon-step at 1e6 over that at 1e3; `steps` counts the 1e6 disc's; the phases are the 1e6
// disc's; the peak memory is the process's (both discs) per 1e6 polygon.
Result scaling_case(int window, int repeats_1e3, int pairs) {
  Result r;
  std::snprintf(r.name, sizeof r.name, "1e6 / 1e3, one process");
  double build_small = 0;
  Scene small = shaken_disc(1e3, 1, &build_small);
  Scene large = shaken_disc(1e6, 1, &r.build_s);
  r.polygons = large.world->model().polygon_count;
  r.steps = static_cast<long>(window) * pairs;
  std::vector<double> ratio;
  for (int k = 0; k < pairs; ++k) {
    const double small_rate =
        small.world->model().polygon_count * window / time_window(*small.world, window, repeats_1e3);
    const double large_rate = r.polygons * static_cast<double>(window) / time_window(*large.world, window, 1);
    ratio.push_back(small_rate / large_rate);
  }
  r.rate = median(ratio);
  set_phases(&r, large.world->profile());
  return r;
}

// --scaling-diagnosis: where the cost per polygon-step at 1e6 over that at 1e3 comes from. Per
// phase, ns per polygon-step of the first `window` steps from the shaken start, for
//   1e3          the baseline disc, one world, its window run 10 times from the same start
//                (the disc 1e3 case takes the median of 100; here the 10 are summed);
//   1e3 fresh    the same disc, each of the 10 windows from a different shaken start (velocity
//                seeds 1000, 1001, ...): no window repeats another;
//   1e3 other    10 discs of that size (lattice seeds 101-110), one window each, in turn: neither
//                the solid nor its data repeat from one window to the next;
//   1e3 x32 same 32 copies of that disc, stepped in turn: 32x the data (beyond the caches), the
//                same branches (every copy takes the same ones);
//   1e3 x32 diff 32 discs of the same size, lattice seeds 101-132, stepped in turn: the data of
//                x32 same, but branches that differ from copy to copy;
//   1e6          one disc;
// and the work per polygon of each (beams, overlapping contacts: a small disc has more surface).
// If x32 same costs about what 1e3 does and x32 diff more, the difference is the branch predictor
// learning the branches of one small solid stepped again and again, not memory. If 1e3 fresh and
// 1e3 other cost what 1e3 does, the baseline's repeated window is not what makes it cheap.
void scaling_diagnosis(int rounds, int window) {
  const int copies = 32;
  std::vector<Scene> same, diff;
  for (int k = 0; k < copies; ++k) {
    double build_s = 0;
    same.push_back(shaken_disc(1e3, 1, &build_s));
    SceneDef def;
    def.lattice.diameter = disc_diameter_for(1e3);
    def.lattice.seed = 101 + k;
    diff.push_back(build_scene(def, 1));
  }
  double build_s = 0;
  Scene large = shaken_disc(1e6, 1, &build_s);
  struct Sum {
    StepProfile p;
    double polygon_steps = 0, beams = 0, contacts = 0, polygons = 0;
    void add(const World& w, int steps) {
      const StepProfile& q = w.profile();
      p.predict += q.predict, p.geometry += q.geometry, p.broad_phase += q.broad_phase, p.contacts += q.contacts;
      p.beams += q.beams, p.accumulate += q.accumulate, p.correct += q.correct;
      polygon_steps += static_cast<double>(w.model().polygon_count) * steps;
      beams += w.intact_beam_count(), contacts += w.contact_count(), polygons += w.model().polygon_count;
    }
  };
  auto print_row = [](const char* name, const Sum& s) {
    const double f = 1e9 / s.polygon_steps;
    std::printf("%-14s %7.1f | %5.1f %5.1f %5.1f %6.1f %5.1f %5.1f %5.1f | %6.3f %6.3f\n", name, s.p.total() * f,
                s.p.predict * f, s.p.geometry * f, s.p.broad_phase * f, s.p.contacts * f, s.p.beams * f,
                s.p.accumulate * f, s.p.correct * f, s.beams / s.polygons, s.contacts / s.polygons);
  };
  auto step_in_turn = [window](std::vector<Scene>& set) {
    Sum s;
    for (Scene& scene : set) shake(*scene.world);
    for (int t = 0; t < window; ++t)
      for (Scene& scene : set) scene.world->step();
    for (Scene& scene : set) s.add(*scene.world, window);
    return s;
  };
  std::printf(
      "fragsim_bench --scaling-diagnosis: ns per polygon-step over the first %d steps of the shaken disc;\n"
      "work per polygon at the window's end (intact beams, overlapping contacts)\n",
      window);
  std::printf("%-14s %7s | %5s %5s %5s %6s %5s %5s %5s | %6s %6s\n", "case", "total", "pred", "geom", "broad", "cont",
              "beams", "accu", "corr", "beams", "contacts");
  for (int round = 0; round < rounds; ++round) {
    std::printf("round %d\n", round + 1);
    Sum single;
    for (int r = 0; r < 10; ++r) {
      shake(*same[0].world);
      for (int t = 0; t < window; ++t) same[0].world->step();
      single.add(*same[0].world, window);
    }
    print_row("1e3", single);
    Sum fresh, other;
    for (int r = 0; r < 10; ++r) {
      shake(*same[0].world, 1000 + static_cast<uint64_t>(round) * 10 + r);
      for (int t = 0; t < window; ++t) same[0].world->step();
      fresh.add(*same[0].world, window);
    }
    print_row("1e3 fresh", fresh);
    for (int r = 0; r < 10; ++r) {
      World& w = *diff[r].world;
      shake(w);
      for (int t = 0; t < window; ++t) w.step();
      other.add(w, window);
    }
    print_row("1e3 other", other);
    print_row("1e3 x32 same", step_in_turn(same));
    print_row("1e3 x32 diff", step_in_turn(diff));
    Sum big;
    shake(*large.world);
    for (int t = 0; t < window; ++t) large.world->step();
    big.add(*large.world, window);
    print_row("1e6", big);
  }
}

// The paper's explosion from the start to the stop rule, one thread: the headline figure.
Result explosion_to_stop(int threads) {
  SceneDef def;
  const auto t0 = Clock::now();
  Scene scene = build_scene(def, threads);
  Result r;
  std::snprintf(r.name, sizeof r.name, "paper explosion, to stop rule");
  r.build_s = seconds(t0);
  World& w = *scene.world;
  r.polygons = w.model().polygon_count;
  r.threads = w.thread_count();
  StopRule stop(RunDef{}, def);  // `fragsim run`'s: run.quiet_steps, run.t_max
  const auto s0 = Clock::now();
  do w.step();
  while (!stop.after_step(w));
  r.steps = w.state().step;
  r.rate = r.polygons * static_cast<double>(r.steps) / seconds(s0);
  set_phases(&r, w.profile());
  return r;
}

// Contacts only, no beams: the same dense disc of polygons with <= 8 vertices in our World
// and in Box2D 2.4.1 (m_radius = 0, friction 0, 8 velocity and 3 position iterations, the same
// initial velocities). Box2D's step is an impulse solver; ours the overlap-force step.
Result contacts_only(bool box2d, double polygons, long steps) {
  LatticeDef lattice;
  lattice.diameter = disc_diameter_for(polygons);
  Tessellation t = build_lattice(lattice);
  // Keep cells of at most 8 vertices (Box2D's limit) and drop the sides: no beams.
  Tessellation kept;
  for (size_t k = 0; k < t.cells.size(); ++k)
    if (t.cells[k].size() <= 8) {
      kept.cells.push_back(t.cells[k]);
      kept.cell_x.push_back(t.cell_x[k]);
      kept.cell_y.push_back(t.cell_y[k]);
      kept.on_boundary.push_back(t.on_boundary[k]);
    }
  const Model model = build_model(kept, 5.0, 5e9, 1e10, lattice.cell);
  Random rng(3);
  std::vector<Vec2> velocity(model.polygon_count);
  for (Vec2& v : velocity) v = Vec2(200 * (rng.uniform() - 0.5), 200 * (rng.uniform() - 0.5));  // cm/s
  Result r;
  r.polygons = model.polygon_count;
  if (!box2d) {
    std::snprintf(r.name, sizeof r.name, "contacts only, fragsim");
    PhysicsDef def;
    def.beams_enabled = false;
    def.breaking_enabled = false;
    World world(model, def, 1);
    for (int k = 0; k < model.polygon_count; ++k) world.set_velocity(k, velocity[k], 0);
    world.initialize();
    Result w = run_world(r.name, world, steps, 5);
    return w;
  }
  std::snprintf(r.name, sizeof r.name, "contacts only, Box2D 2.4.1");
  // Box2D in its own units: 1 length unit = 1 cm here (polygons ~1 unit, as Box2D prefers).
  b2World world(b2Vec2(0, 0));
  for (int k = 0; k < model.polygon_count; ++k) {
    b2BodyDef body;
    body.type = b2_dynamicBody;
    body.position.Set(static_cast<float>(model.initial_position[k].x()),
                      static_cast<float>(model.initial_position[k].y()));
    body.linearVelocity.Set(static_cast<float>(velocity[k].x() * 1e-2), static_cast<float>(velocity[k].y() * 1e-2));
    b2Body* b = world.CreateBody(&body);
    b2Vec2 points[8];
    const int n = model.vertex_count(k);
    for (int v = 0; v < n; ++v) {
      const Vec2& p = model.local_vertices[model.vertex_begin[k] + v];
      points[v].Set(static_cast<float>(p.x()), static_cast<float>(p.y()));
    }
    b2PolygonShape shape;
    shape.Set(points, n);
    shape.m_radius = 0;
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.density = 5;
    fixture.friction = 0;
    b->CreateFixture(&fixture);
  }
  std::vector<double> per_step;
  for (int block = 0; block < 5; ++block) {
    const auto t0 = Clock::now();
    for (long s = 0; s < steps / 5; ++s) world.Step(1.0f / 60.0f, 8, 3);
    per_step.push_back(seconds(t0) / static_cast<double>(steps / 5));
  }
  std::sort(per_step.begin(), per_step.end());
  r.steps = steps;
  r.rate = r.polygons / per_step[2];
  return r;
}

// Runs a case in a child process; the child reports its Result and peak memory through a pipe.
template <typename F>
Result isolated(F f) {
  int fd[2];
  if (pipe(fd) != 0) return Result{};
  const pid_t pid = fork();
  if (pid == 0) {
    close(fd[0]);
    Result r = f();
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    r.peak_kb_per_polygon = r.polygons ? static_cast<double>(usage.ru_maxrss) / r.polygons : 0;
    if (write(fd[1], &r, sizeof r) != static_cast<ssize_t>(sizeof r)) _exit(1);
    _exit(0);
  }
  close(fd[1]);
  Result r;
  const ssize_t got = read(fd[0], &r, sizeof r);
  close(fd[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  if (got != static_cast<ssize_t>(sizeof r)) std::snprintf(r.name, sizeof r.name, "(case failed)");
  return r;
}

// One case of another fragsim_bench binary (--baseline: today's code, built from an earlier
// commit), run as its own process right after this binary's, so that both see the same machine
// in the same round. Its figures come back through its CSV (the format has not changed since
// 0.1.0); its printed lines are dropped. A failure gives a Result with no polygons.
// The other binary matches --only NAME as a substring, as this one does: for "disc 1e5" it also
// runs "disc 1e5, 2 threads" (time spent, not a wrong figure: the row is picked by its full name).
// table2_seeds > 0: the baseline's Table 2 sweep instead (name matching no case); the Result's
// rate is then the sweep's wall time, seconds.
Result baseline_case(const std::string& binary, const char* name, bool quick, double max_polygons,
                     int table2_seeds = 0) {
  namespace fs = std::filesystem;
  const fs::path csv = fs::temp_directory_path() / ("fragsim_bench_baseline_" + std::to_string(getpid()) + ".csv");
  fs::remove(csv);
  const std::string max = std::to_string(max_polygons);
  std::vector<std::string> args = {binary, "--only", name, "--max-polygons", max, "--csv", csv.string()};
  if (quick) args.push_back("--quick");
  if (table2_seeds > 0) args.insert(args.end(), {"--table2", std::to_string(table2_seeds)});
  Result r;
  std::snprintf(r.name, sizeof r.name, "%s", name);
  std::fflush(nullptr);  // nothing of ours left in a buffer for the child to write out
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    if (null < 0 || dup2(null, STDOUT_FILENO) < 0 || dup2(null, STDERR_FILENO) < 0) _exit(127);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv(binary.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    fs::remove(csv);
    return r;
  }
  std::ifstream in(csv);
  const std::string key = table2_seeds > 0 ? "\"Table 2 sweep, " + std::to_string(table2_seeds) + " seeds\","
                                           : std::string("\"") + name + "\",";
  for (std::string line; std::getline(in, line);) {
    if (line.compare(0, key.size(), key) != 0) continue;
    std::vector<double> field;
    for (size_t at = key.size(); at <= line.size();) {
      const size_t comma = std::min(line.find(',', at), line.size());
      field.push_back(comma > at ? std::atof(line.substr(at, comma - at).c_str()) : 0.0);
      at = comma + 1;
    }
    if (table2_seeds > 0) {
      r.polygons = 1;
      r.rate = field.back();  // wall_s
      break;
    }
    if (field.size() < 13) break;
    r.polygons = static_cast<int>(field[0]);
    r.threads = static_cast<int>(field[1]);
    r.steps = static_cast<long>(field[2]);
    r.build_s = field[3];
    r.rate = field[4];
    r.peak_kb_per_polygon = field[5];
    for (int k = 0; k < 7; ++k) r.phase[k] = field[6 + k];
    break;
  }
  fs::remove(csv);
  return r;
}

void print(const Result& r, const char* target) {
  std::printf("%-34s %9d %3d %7ld %8.2f %12.3e %8.2f |", r.name, r.polygons, r.threads, r.steps, r.build_s, r.rate,
              r.peak_kb_per_polygon);
  for (double p : r.phase) std::printf(" %5.1f", p);
  std::printf(" | %s\n", target);
  std::fflush(stdout);
}

}  // namespace

// --clip-pairs: the contact kernel alone, on the pairs that dominate a dense solid's contacts:
// the overlapping bonded neighbours of the shaken 10^4 disc after 30 steps (its world-frame
// vertices frozen there), each clipped as the step clips it (from the common side, with its
// reach from the body frame, the paper's law), the pairs the step gives that hint to (both
// edges known). Per round, the best of 20 passes over all of them, in ns a pair, for
// convex_overlap (the clip, area, centroid and crossings) and compute_contact (that and the
// force law); the medians over the rounds. These are the kernel's figures in isolation, its data
// in the cache, for comparing builds of it, not the step's cost per pair. A checksum of every
// field of every result (their bit patterns, FNV-1a) tells two builds' arithmetic apart: equal
// checksums, the same results bit for bit (but for a hash collision).
uint64_t fnv1a(uint64_t hash, const void* data, size_t size) {
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (size_t k = 0; k < size; ++k) hash = (hash ^ bytes[k]) * 1099511628211ull;
  return hash;
}
uint64_t hash_doubles(uint64_t hash, std::initializer_list<double> values) {
  for (double v : values) hash = fnv1a(hash, &v, sizeof v);
  return hash;
}
uint64_t hash_overlap(uint64_t h, const ConvexOverlap& o) {
  h = fnv1a(h, &o.crossing_count, sizeof o.crossing_count);
  return hash_doubles(h, {o.area, o.centroid.x(), o.centroid.y(), o.first_crossing.x(), o.first_crossing.y(),
                          o.second_crossing.x(), o.second_crossing.y(), o.chord_sum.x(), o.chord_sum.y(),
                          o.b_normal_sum.x(), o.b_normal_sum.y(), o.b_moment});
}
uint64_t hash_contact(uint64_t h, const Contact& c) {
  const int kind = static_cast<int>(c.kind);
  h = fnv1a(h, &kind, sizeof kind);
  return hash_doubles(h, {c.area, c.normal.x(), c.normal.y(), c.point.x(), c.point.y(), c.force, c.energy, c.stiffness});
}

void clip_pairs(int rounds) {
  double build_s = 0;
  Scene scene = shaken_disc(1e4, 1, &build_s);
  World& world = *scene.world;
  const Model& m = world.model();
  shake(world);
  for (int s = 0; s < 30; ++s) world.step();
  std::vector<Vec2> v(m.local_vertices.size());
  for (int k = 0; k < m.polygon_count; ++k) world.world_vertices(k, &v[m.vertex_begin[k]]);
  struct Pair {
    int i, j, edge;
    double reach;
  };
  auto contact = [&](const Pair& q, int b, Contact* c) {
    return compute_contact(&v[m.vertex_begin[q.i]], m.vertex_count(q.i), world.position(q.i),
                           m.equal_area_diameter[q.i], &v[m.vertex_begin[q.j]], m.vertex_count(q.j),
                           world.position(q.j), m.equal_area_diameter[q.j], std::min(m.area[q.i], m.area[q.j]), m.Y, c,
                           q.edge, ContactLaw::kPaper, m.beam_section[b], q.reach);
  };
  auto hinted = [](int edge) { return edge >= 0 && edge <= INT8_MAX; };  // as World::update_pairs
  std::vector<Pair> pairs;
  std::vector<int> beam_of;
  for (int b = 0; b < m.beam_count; ++b) {
    const int j = m.beam_j[b], k = m.beam_edge_j[b];
    if (!hinted(m.beam_edge_i[b]) || !hinted(k)) continue;
    const Pair q{m.beam_i[b], j, k, edge_reach(&m.local_vertices[m.vertex_begin[j]], m.vertex_count(j), k)};
    Contact c;
    if (contact(q, b, &c)) pairs.push_back(q), beam_of.push_back(b);
  }
  std::printf("clip pairs: %zu overlapping bonded pairs of %d (the shaken 10^4 disc, %d polygons, after 30 steps)\n",
              pairs.size(), m.beam_count, m.polygon_count);
  std::vector<double> overlap_ns, contact_ns, lanes_ns;
  std::vector<ConvexOverlap> overlaps(pairs.size()), lane_overlaps(pairs.size());
  std::vector<Contact> contacts(pairs.size());
  const bool lanes = lanes_enabled();
  size_t lanes_taken = 0;
  // The same overlaps eight pairs at a time (sim/clip_lanes.h), as World clips them; the pairs
  // the lanes leave, one by one.
  auto clip_in_lanes = [&] {
    lanes_taken = 0;
    OverlapBatch batch;
    bool overlapping[kOverlapLanes];
    for (size_t first = 0; first < pairs.size(); first += kOverlapLanes) {
      batch.used = static_cast<int>(std::min<size_t>(kOverlapLanes, pairs.size() - first));
      for (int lane = 0; lane < batch.used; ++lane) {
        const Pair& q = pairs[first + lane];
        batch.a_begin[lane] = m.vertex_begin[q.i];
        batch.na[lane] = m.vertex_count(q.i);
        batch.b_begin[lane] = m.vertex_begin[q.j];
        batch.nb[lane] = m.vertex_count(q.j);
        batch.first_edge[lane] = q.edge;
        batch.first_edge_reach[lane] = q.reach;
        batch.area_tolerance[lane] = 0;
      }
      const unsigned done = convex_overlap_lanes(v.data(), batch, &lane_overlaps[first], overlapping);
      for (int lane = 0; lane < batch.used; ++lane) {
        const Pair& q = pairs[first + lane];
        if (done >> lane & 1) {
          ++lanes_taken;
          continue;
        }
        convex_overlap(&v[m.vertex_begin[q.i]], m.vertex_count(q.i), &v[m.vertex_begin[q.j]], m.vertex_count(q.j),
                       &lane_overlaps[first + lane], 0, q.edge, false, q.reach);
      }
    }
  };
  for (int round = 0; round < rounds; ++round) {
    double best_overlap = INFINITY, best_contact = INFINITY, best_lanes = INFINITY;
    for (int pass = 0; pass < 20; ++pass) {
      if (lanes) {
        auto t0 = Clock::now();
        clip_in_lanes();
        best_lanes = std::min(best_lanes, seconds(t0));
      }
      auto t0 = Clock::now();
      for (size_t p = 0; p < pairs.size(); ++p) {
        const Pair& q = pairs[p];
        convex_overlap(&v[m.vertex_begin[q.i]], m.vertex_count(q.i), &v[m.vertex_begin[q.j]], m.vertex_count(q.j),
                       &overlaps[p], 0, q.edge, false, q.reach);
      }
      best_overlap = std::min(best_overlap, seconds(t0));
      t0 = Clock::now();
      for (size_t p = 0; p < pairs.size(); ++p) contact(pairs[p], beam_of[p], &contacts[p]);
      best_contact = std::min(best_contact, seconds(t0));
    }
    overlap_ns.push_back(1e9 * best_overlap / static_cast<double>(pairs.size()));
    contact_ns.push_back(1e9 * best_contact / static_cast<double>(pairs.size()));
    lanes_ns.push_back(1e9 * best_lanes / static_cast<double>(pairs.size()));
    std::printf("round %d: convex_overlap %.1f ns a pair, compute_contact %.1f ns a pair, convex_overlap in lanes %.1f\n",
                round + 1, overlap_ns.back(), contact_ns.back(), lanes ? lanes_ns.back() : NAN);
  }
  if (lanes) {
    uint64_t scalar_sum = 14695981039346656037ull, lanes_sum = scalar_sum;
    for (const ConvexOverlap& o : overlaps) scalar_sum = hash_overlap(scalar_sum, o);
    for (const ConvexOverlap& o : lane_overlaps) lanes_sum = hash_overlap(lanes_sum, o);
    std::printf("lanes (AVX-512, 8 pairs at a time): %zu of the %zu pairs taken, the rest one by one; median %.1f ns a "
                "pair, %.2fx convex_overlap; results %s\n",
                lanes_taken, pairs.size(), median(lanes_ns), median(overlap_ns) / median(lanes_ns),
                scalar_sum == lanes_sum ? "the same bit for bit" : "DIFFERENT");
  } else {
    std::printf("lanes: off (%s)\n", lanes_available() ? "switched off" : "this CPU has no AVX-512");
  }
  uint64_t checksum = 14695981039346656037ull;  // of the last pass's results (every pass gives the same)
  for (const ConvexOverlap& o : overlaps) checksum = hash_overlap(checksum, o);
  for (const Contact& c : contacts) checksum = hash_contact(checksum, c);
  std::printf(
      "median of %d rounds: convex_overlap %.1f ns a pair, compute_contact %.1f ns a pair; checksum of every "
      "result %016llx\n",
      rounds, median(overlap_ns), median(contact_ns), static_cast<unsigned long long>(checksum));
}

int main(int argc, char** argv) {
  bool quick = false;
  std::string csv;
  std::string only;  // run only the cases whose name contains this
  double max_polygons = 1e6;
  int rounds = 1;
  int table2_seeds = 0;  // > 0: also time the Table 2 sweep with this many seeds per point
  bool diagnosis = false, clip = false;
  std::string baseline;  // another fragsim_bench binary whose cases run beside ours, round by round
  bool baseline_given = false;  // (an empty --baseline, say a failed $(baseline.sh ...), is an error)
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--quick"))
      quick = true;
    else if (!std::strcmp(argv[k], "--csv") && k + 1 < argc)
      csv = argv[++k];
    else if (!std::strcmp(argv[k], "--max-polygons") && k + 1 < argc)
      max_polygons = std::atof(argv[++k]);
    else if (!std::strcmp(argv[k], "--only") && k + 1 < argc)
      only = argv[++k];
    else if (!std::strcmp(argv[k], "--baseline") && k + 1 < argc)
      baseline = argv[++k], baseline_given = true;
    else if (!std::strcmp(argv[k], "--rounds") && k + 1 < argc && std::atoi(argv[k + 1]) >= 1)
      rounds = std::atoi(argv[++k]);
    else if (!std::strcmp(argv[k], "--table2"))
      table2_seeds = k + 1 < argc && std::atoi(argv[k + 1]) >= 1 ? std::atoi(argv[++k]) : 32;
    else if (!std::strcmp(argv[k], "--scaling-diagnosis"))
      diagnosis = true;
    else if (!std::strcmp(argv[k], "--clip-pairs"))
      clip = true;
    else if (!std::strcmp(argv[k], "--callgrind")) {
      SceneDef def;
      Scene scene = build_scene(def);
      for (int s = 0; s < 200; ++s) scene.world->step();
      return 0;
    } else {
      std::fprintf(
          stderr,
          "usage: fragsim_bench [--quick] [--rounds N] [--table2 [SEEDS]] [--csv FILE] [--max-polygons N] [--only NAME]"
          " [--baseline BIN]"
          " | --scaling-diagnosis [--rounds N] | --clip-pairs [--rounds N] | --callgrind\n");
      return 2;
    }
  }
  if (baseline_given && (baseline.empty() || access(baseline.c_str(), X_OK) != 0)) {
    std::fprintf(stderr, "fragsim_bench: --baseline '%s': not an executable file\n", baseline.c_str());
    return 2;
  }
  if (clip) {
    if (diagnosis || !csv.empty() || baseline_given || quick || table2_seeds > 0 || !only.empty()) {
      std::fprintf(stderr, "fragsim_bench: --clip-pairs takes only --rounds N\n");
      return 2;
    }
    clip_pairs(rounds);
    return 0;
  }
  if (diagnosis) {
    scaling_diagnosis(rounds, 30);
    return 0;
  }
  if (quick) max_polygons = std::min(max_polygons, 1e5);
  struct Case {
    const char* name;
    const char* target;
    std::function<Result()> run;
  };
  std::vector<Case> cases;
  auto wanted = [&](const char* name) { return only.empty() || std::string(name).find(only) != std::string::npos; };
  auto add_case = [&](const char* name, const char* target, std::function<Result()> run) {
    if (wanted(name)) cases.push_back({name, target, std::move(run)});
  };
  add_case("paper explosion, to stop rule", ">= 8.0e6 polygon-steps/s on one core",
           [] { return explosion_to_stop(1); });
  // The scaling cases: one window of steps for every size, repeated up to ~3e6 polygon-steps.
  const int window = quick ? 10 : 30;
  const int repeats_1e3 = quick ? 20 : 100, repeats_1e4 = quick ? 2 : 10;
  add_case("disc 1e3", "baseline of the scaling", [=] { return disc_case("disc 1e3", 1e3, window, repeats_1e3, 1); });
  add_case("disc 1e4", "", [=] { return disc_case("disc 1e4", 1e4, window, repeats_1e4, 1); });
  add_case("disc 1e5", ">= 5.0e6 per core", [=] { return disc_case("disc 1e5", 1e5, window, 1, 1); });
  add_case("disc 1e5, 2 threads", ">= 1.85x one thread",
           [=] { return disc_case("disc 1e5, 2 threads", 1e5, window, 1, 2); });
  if (max_polygons >= 1e6)
    add_case("disc 1e6", "<= 2 KB/polygon (cost: the one-process case)",
             [=] { return disc_case("disc 1e6", 1e6, window, 1, 1); });
  if (max_polygons >= 1e6)
    add_case("1e6 / 1e3, one process", "the rate column is the ratio: <= 1.15",
             [=] { return scaling_case(window, repeats_1e3, 3); });
  add_case("contacts only, fragsim", ">= 3.0e6 per core; >= 2x Box2D 2.4.1", [=] { return contacts_only(false, 1e4, quick ? 50 : 200); });
  add_case("contacts only, Box2D 2.4.1", "baseline", [=] { return contacts_only(true, 1e4, quick ? 50 : 200); });

  // Rounds: every case once per round, in the same order, so a drift in the machine's speed
  // (this project's machine drifts by up to ~30 % over minutes) touches all cases alike. Each
  // figure below is the median over rounds; each ratio is taken within a round, then the median.
  std::printf(
      "fragsim_bench: full physics (beams, contacts, breaking); disc N: N polygons shaken at ~1 m/s; %d round%s\n",
      rounds, rounds > 1 ? "s" : "");
  std::printf("%-34s %9s %3s %7s %8s %12s %8s | %% of step: pred  geom broad  cont beams  accu  corr | target\n",
              "case", "polygons", "thr", "steps", "build_s", "rate/s", "KB/poly");
  std::vector<std::vector<Result>> by_case(cases.size()), by_case_base(cases.size());
  for (int round = 0; round < rounds; ++round) {
    if (rounds > 1) std::printf("round %d\n", round + 1);
    for (size_t c = 0; c < cases.size(); ++c) {
      by_case[c].push_back(isolated(cases[c].run));
      print(by_case[c].back(), cases[c].target);
      if (!baseline.empty()) {
        by_case_base[c].push_back(baseline_case(baseline, cases[c].name, quick, max_polygons));
        Result shown = by_case_base[c].back();
        std::snprintf(shown.name, sizeof shown.name, "  baseline: %.22s", cases[c].name);
        print(shown, "(--baseline, same round)");
      }
    }
  }
  auto index_of = [&](const char* name) {
    for (size_t c = 0; c < cases.size(); ++c)
      if (!std::strcmp(cases[c].name, name)) return static_cast<int>(c);
    return -1;
  };
  // A round whose child failed (killed for memory, say) reports no polygons: it is left out of
  // every figure and ratio, and counted.
  auto ok = [](const Result& r) { return r.polygons > 0 && r.rate > 0; };
  for (size_t c = 0; c < cases.size(); ++c) {
    const long failed = std::count_if(by_case[c].begin(), by_case[c].end(), [&](const Result& r) { return !ok(r); });
    if (failed) std::printf("  %s: %ld of %d rounds failed and are left out\n", cases[c].name, failed, rounds);
    const long failed_base =
        std::count_if(by_case_base[c].begin(), by_case_base[c].end(), [&](const Result& r) { return !ok(r); });
    if (failed_base) std::printf("  baseline %s: %ld of %d rounds failed and are left out\n", cases[c].name, failed_base, rounds);
  }
  // The figures of one set of results (ours, or the baseline's), each the median over the rounds;
  // ratios are taken within a round first.
  using Set = std::vector<std::vector<Result>>;
  auto rates = [&](const Set& set, int c) {
    std::vector<double> v;
    if (c >= 0)
      for (const Result& r : set[c])
        if (ok(r)) v.push_back(r.rate);
    return v;
  };
  auto ratios = [&](const Set& set, int top, int bottom) {
    std::vector<double> v;
    if (top >= 0 && bottom >= 0)
      for (size_t round = 0; round < set[top].size() && round < set[bottom].size(); ++round)
        if (ok(set[top][round]) && ok(set[bottom][round])) v.push_back(set[top][round].rate / set[bottom][round].rate);
    return v;
  };
  auto spread = [&](const std::vector<double>& v) {
    if (v.size() < 2) return std::string();
    char text[96];
    const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
    std::snprintf(text, sizeof text, " [%.3g - %.3g]", *lo, *hi);
    return std::string(text);
  };
  const int explosion = index_of("paper explosion, to stop rule"), d3 = index_of("disc 1e3"), d5 = index_of("disc 1e5"),
            d5t = index_of("disc 1e5, 2 threads"), d6 = index_of("disc 1e6"), one = index_of("1e6 / 1e3, one process"),
            ours = index_of("contacts only, fragsim"), box = index_of("contacts only, Box2D 2.4.1");
  // The Table 2 sweep (13 points x SEEDS seeds, the paper's contact law) timed end to end on all
  // cores, as `fragsim sweep table2 --seeds SEEDS` runs it, into a scratch folder removed after.
  double table2_wall = 0, table2_wall_base = NAN;
  int table2_runs = 0;
  if (table2_seeds > 0) {
    namespace fs = std::filesystem;
    const fs::path scratch = fs::temp_directory_path() / ("fragsim_bench_table2_" + std::to_string(getpid()));
    fs::remove_all(scratch);
    SweepOptions options;
    options.out_dir = scratch.string();
    options.seeds = table2_seeds;
    const SweepDef def = load_sweep(sweep_path("table2"));
    std::fflush(stdout);
    const auto t0 = Clock::now();
    const int status = run_sweep(def, options);
    table2_wall = seconds(t0);
    for (const auto& series : def.series) table2_runs += static_cast<int>(series.values.size()) * table2_seeds;
    fs::remove_all(scratch);
    if (status != 0) {
      std::fprintf(stderr, "fragsim_bench: the Table 2 sweep failed (status %d)\n", status);
      return 1;
    }
    if (!baseline.empty()) {
      const Result r = baseline_case(baseline, "(no case)", false, 0, table2_seeds);
      if (ok(r))
        table2_wall_base = r.rate;
      else
        std::fprintf(stderr, "fragsim_bench: the baseline's Table 2 sweep (%s) failed: no baseline figure\n",
                     baseline.c_str());
    }
  }

  // Every target of the second round of performance work (issue #26) beside this build's figure,
  // the figure the issue was filed with ("filed": this machine, 0.1.0) and, with --baseline, the
  // baseline binary's figure measured in the same rounds with the ratio of the two.
  std::printf("\ntargets (%s):\n",
              rounds > 1 ? "medians over the rounds; ratios within a round, then the median" : "this run");
  std::printf("  %-52s %-26s %-10s %-10s %-9s %-10s %s\n", "figure", "this build [range]", "baseline", "this/base",
              "filed", "target", "met");
  auto row = [&](const char* what, const std::vector<double>& v, const std::vector<double>& base, double filed,
                 double target, bool at_least, const char* unit) {
    const double m = median(v), b = median(base);
    char figure[64], base_text[24] = "-", ratio[24] = "-", filed_text[24], target_text[24];
    std::snprintf(figure, sizeof figure, "%.3g%s%s", m, unit, spread(v).c_str());
    if (!base.empty()) {
      std::snprintf(base_text, sizeof base_text, "%.3g%s", b, unit);
      std::snprintf(ratio, sizeof ratio, "%.3fx", m / b);
    }
    // NaN filed or target: none for this row (shown, not judged).
    std::snprintf(filed_text, sizeof filed_text, "%.3g%s", filed, unit);
    if (std::isnan(filed)) std::snprintf(filed_text, sizeof filed_text, "-");
    std::snprintf(target_text, sizeof target_text, "%s %.3g%s", at_least ? ">=" : "<=", target, unit);
    const bool met = at_least ? m >= target : m <= target;  // NaN (no figure) is never met
    std::printf("  %-52s %-26s %-10s %-10s %-9s %-10s %s\n", what, figure, base_text, ratio, filed_text,
                std::isnan(target) ? "-" : target_text, std::isnan(target) ? "-" : met ? "yes" : "no");
  };
  if (explosion >= 0)
    row("paper explosion to the stop rule, 1 thread (/s)", rates(by_case, explosion), rates(by_case_base, explosion),
        4.75e6, 8e6, true, "");
  if (d5 >= 0) row("disc 1e5, full physics, 1 thread (/s)", rates(by_case, d5), rates(by_case_base, d5), 2.43e6, 5e6, true, "");
  if (d5 >= 0 && d5t >= 0)
    row("disc 1e5, 2 threads / 1 thread", ratios(by_case, d5t, d5), ratios(by_case_base, d5t, d5), 1.91, 1.85, true, "x");
  if (one >= 0)
    row("cost per polygon-step 1e6 / 1e3, one process", rates(by_case, one), rates(by_case_base, one), 1.24, 1.15, false,
        "");
  if (d6 >= 0 && d3 >= 0)
    row("  the same, separate processes (not a target)", ratios(by_case, d3, d6), ratios(by_case_base, d3, d6), 1.28,
        NAN, false, "");
  if (d6 >= 0) {
    auto peak = [&](const Set& set) {
      std::vector<double> v;
      for (const Result& r : set[d6])
        if (ok(r)) v.push_back(r.peak_kb_per_polygon);
      return v;
    };
    row("peak memory at 1e6 (KB/polygon)", peak(by_case), peak(by_case_base), 1.95, 2, false, "");
  }
  if (ours >= 0) {
    row("contacts only, dense 1e4 disc, 1 thread (/s)", rates(by_case, ours), rates(by_case_base, ours), 1.6e6, 3e6,
        true, "");
    // Box2D v3.2 is not a Debian package and is not built here: its figure is the one recorded
    // in issue #26 (built from its sources with AVX2, one thread, 9930 polygons, contacts only).
    std::vector<double> v3;
    for (double r : rates(by_case, ours)) v3.push_back(r / 1.9e6);
    row("  the same / Box2D v3.2's recorded 1.9e6 at 9930", v3, {}, 1.6 / 1.9, 1.5, true, "x");
  }
  if (ours >= 0 && box >= 0)
    row("  fragsim / Box2D 2.4.1 (built here), same round", ratios(by_case, ours, box), ratios(by_case_base, ours, box),
        3.13, 2, true, "x");
  if (table2_seeds > 0) {
    char what[80];
    std::snprintf(what, sizeof what, "Table 2 sweep, %d seeds, %u threads (s)", table2_seeds,
                  std::max(1u, std::thread::hardware_concurrency()));
    std::vector<double> base;
    if (!std::isnan(table2_wall_base)) base.push_back(table2_wall_base);
    // The target is for 32 seeds; with fewer the row is shown but cannot be judged by it.
    row(what, {table2_wall}, base, table2_seeds == 32 ? 875 : NAN, table2_seeds == 32 ? 480 : NAN, false, "");
  }
  std::printf(
      "  (filed: this project's machine at 0.1.0, when #26 was filed; the explosion then ran to run.t_max, not the stop "
      "rule. this/base: above 1 is faster for rates, slower for costs, memory and seconds)\n");
  if (!csv.empty()) {
    // One row per case: the median rate and its range; phases and memory of the median round
    // (the upper middle one for an even count).
    std::ofstream out(csv);
    out << "case,polygons,threads,steps,build_s,rate_per_s,peak_kb_per_polygon,predict_pct,geometry_pct,broad_pct,"
           "contacts_pct,beams_pct,accumulate_pct,correct_pct,rounds,rate_min,rate_max,wall_s\n";
    // With --baseline, the baseline's rows follow ours, their names prefixed "baseline: ".
    for (const Set* set : {&by_case, &by_case_base}) {
      for (size_t c = 0; c < cases.size(); ++c) {
        if ((*set)[c].empty()) continue;
        const std::string name = std::string(set == &by_case ? "" : "baseline: ") + cases[c].name;
        std::vector<Result> sorted;
        for (const Result& r : (*set)[c])
          if (ok(r)) sorted.push_back(r);
        if (sorted.empty()) {
          out << '"' << name << " (every round failed)\"" << std::string(17, ',') << '\n';  // 18 columns
          continue;
        }
        std::sort(sorted.begin(), sorted.end(), [](const Result& l, const Result& r) { return l.rate < r.rate; });
        const Result& r = sorted[sorted.size() / 2];
        out << '"' << name << "\"," << r.polygons << ',' << r.threads << ',' << r.steps << ',' << r.build_s << ','
            << median(rates(*set, static_cast<int>(c))) << ',' << r.peak_kb_per_polygon;
        for (double p : r.phase) out << ',' << p;
        out << ',' << sorted.size() << ',' << sorted.front().rate << ',' << sorted.back().rate << ",\n";
      }
    }
    // The sweep's row: its wall time; rate_per_s is runs per second.
    if (table2_seeds > 0)
      out << "\"Table 2 sweep, " << table2_seeds << " seeds\",0," << std::max(1u, std::thread::hardware_concurrency())
          << ',' << table2_runs << ",0," << table2_runs / table2_wall << ",,,,,,,,,1,,," << table2_wall << '\n';
    if (table2_seeds > 0 && !std::isnan(table2_wall_base))
      out << "\"baseline: Table 2 sweep, " << table2_seeds << " seeds\",0,"
          << std::max(1u, std::thread::hardware_concurrency()) << ',' << table2_runs << ",0,"
          << table2_runs / table2_wall_base << ",,,,,,,,,1,,," << table2_wall_base << '\n';
    if (!out) {
      std::fprintf(stderr, "fragsim_bench: cannot write %s\n", csv.c_str());
      return 1;
    }
    std::printf("wrote %s\n", csv.c_str());
  }
  return 0;
}
