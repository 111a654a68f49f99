// Stepping benchmark: polygon-steps per second for the paper's explosion disc (~1100 polygons)
// and a 10^5-polygon disc, with the per-phase profile. Prints a table; never a test.
//   fragsim_bench [--quick]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "sim/scene.h"

namespace {

using namespace fragsim;
using Clock = std::chrono::steady_clock;

struct Case {
  const char* name;
  double diameter;  // cm
  int steps;
};

void run_case(const Case& c) {
  SceneDef def;
  def.lattice.diameter = c.diameter;
  const auto t0 = Clock::now();
  Scene scene = build_scene(def);
  const double build_s = std::chrono::duration<double>(Clock::now() - t0).count();
  World& world = *scene.world;
  std::vector<double> per_block;
  const int blocks = 5;
  for (int b = 0; b < blocks; ++b) {
    const auto s0 = Clock::now();
    for (int s = 0; s < c.steps / blocks; ++s) world.step();
    per_block.push_back(std::chrono::duration<double>(Clock::now() - s0).count() / (c.steps / blocks));
  }
  std::sort(per_block.begin(), per_block.end());
  const double median = per_block[blocks / 2];
  const int n = world.model().polygon_count;
  const StepProfile& p = world.profile();
  const double total = p.total();
  std::printf("%-22s %9d %8d %9.3f %14.3e %12.3f |", c.name, n, c.steps, build_s, n / median, median * 1e3);
  for (double phase : {p.predict, p.geometry, p.broad_phase, p.contacts, p.beams, p.correct})
    std::printf(" %5.1f", 100 * phase / total);
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  if (argc > 1 && std::strcmp(argv[1], "--callgrind") == 0) {
    // 200 steps of the paper explosion, for instruction counts under valgrind --tool=callgrind.
    SceneDef def;
    Scene scene = build_scene(def);
    for (int s = 0; s < 200; ++s) scene.world->step();
    return 0;
  }
  std::printf("fragsim_bench: explosion scene, full physics (beams, contacts, breaking), 1 thread\n");
  std::printf("%-22s %9s %8s %9s %14s %12s | %% of step: predict geometry broad contacts beams correct\n", "case",
              "polygons", "steps", "build_s", "poly-steps/s", "ms/step(med)");
  run_case({"paper disc d=40cm", 40, quick ? 100 : 1000});
  run_case({"1e5 disc d=382cm", 382, quick ? 10 : 100});
  return 0;
}
