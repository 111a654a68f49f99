// SPDX-License-Identifier: GPL-3.0-or-later
// The step (sim/world.h): conservation on a beam-only lattice, determinism, stability estimate.
#include "sim/lanes.h"
#include "sim/world.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include "sim/lattice.h"
#include "sim/random.h"

namespace fragsim {
namespace {

Model small_disc_model(double diameter, uint64_t seed) {
  LatticeDef lattice;
  lattice.diameter = diameter;
  lattice.seed = seed;
  return build_model(build_lattice(lattice), 5.0, 5e9, 1e10, lattice.cell);
}

// Random velocities of ~1 m/s and spins of ~100 rad/s (strains ~1e-4: linear regime).
void kick_randomly(World& world, uint64_t seed) {
  Random rng(seed);
  for (int k = 0; k < world.model().polygon_count; ++k)
    world.set_velocity(k, Vec2(200 * (rng.uniform() - 0.5), 200 * (rng.uniform() - 0.5)), 200 * (rng.uniform() - 0.5));
  world.initialize();
}

struct Momenta {
  Vec2 linear = Vec2::Zero();
  double angular = 0;
  double linear_scale = 0, angular_scale = 0;  // sum of magnitudes, for relative errors
};

Momenta momenta(const World& w) {
  Momenta m;
  const Model& model = w.model();
  for (int k = 0; k < model.polygon_count; ++k) {
    const Vec2 p = model.mass[k] * w.velocity(k);
    const Vec2 r = w.position(k);
    m.linear += p;
    m.linear_scale += p.norm();
    m.angular += cross(r, p) + model.inertia[k] * w.angular_velocity(k);
    m.angular_scale += r.norm() * p.norm() + model.inertia[k] * std::abs(w.angular_velocity(k));
  }
  return m;
}

PhysicsDef beams_only(double dt) {
  PhysicsDef def;
  def.dt = dt;
  def.contacts_enabled = false;
  def.breaking_enabled = false;
  return def;
}

// Returns the largest relative deviation of the total energy over `steps` steps.
double energy_drift(double dt, int steps) {
  World world(small_disc_model(16, 5), beams_only(dt));
  kick_randomly(world, 11);
  const double e0 = world.energies().total();
  double worst = 0;
  for (int s = 0; s < steps; ++s) {
    world.step();
    if (s % 50 == 49) {
      const double e = world.energies().total();
      worst = std::max(worst, std::abs(e - e0) / e0);
      if (!std::isfinite(e)) return INFINITY;
    }
  }
  return worst;
}

// Core issue acceptance: 10^4 steps on a beam-only lattice keep linear and angular momentum
// within 1e-10 relative (forces are applied in equal and opposite pairs; torques balance).
TEST(World, BeamLatticeConservesMomentum) {
  World world(small_disc_model(16, 5), beams_only(1e-6));
  kick_randomly(world, 11);
  const Momenta m0 = momenta(world);
  for (int s = 0; s < 10000; ++s) world.step();
  const Momenta m1 = momenta(world);
  std::printf("linear %.3e angular %.3e (relative change)\n", (m1.linear - m0.linear).norm() / m0.linear_scale,
              std::abs(m1.angular - m0.angular) / m0.angular_scale);
  EXPECT_LT((m1.linear - m0.linear).norm() / m0.linear_scale, 1e-10);
  EXPECT_LT(std::abs(m1.angular - m0.angular) / m0.angular_scale, 1e-10);
}

// Energy drifts by < 1e-6 relative at the paper's dt = 1e-6 s (measured: 5.4e-7; the Gear
// start-up from Taylor derivatives matters: with r3..r5 = 0 it is 3.6e-4), 5th order in dt
// (half the step: 1.7e-8), and clearly more at 10x dt, beyond the Gear stability limit
// (omega*dt ~ 0.8): there it grows without bound.
TEST(World, BeamLatticeEnergyDriftShrinksWithStep) {
  const double drift = energy_drift(1e-6, 10000);
  const double drift_half = energy_drift(5e-7, 20000);
  const double drift_large = energy_drift(1e-5, 1000);
  std::printf("energy drift: %.3e at dt = 1e-6 s, %.3e at 5e-7 s, %.3e at 1e-5 s\n", drift, drift_half, drift_large);
  EXPECT_LT(drift, 1e-6);
  EXPECT_LT(drift_half, drift / 8);         // at least 3rd order; 5th order gives 1/32
  EXPECT_FALSE(drift_large < 100 * drift);  // also true when it overflows to inf
}

// Contacts and beams, no breaking, random kicks of ~1 m/s for 5 ms: every pair of neighbours
// touches, so overlaps open and close all the time. Returns the largest |K + U_beam + V - E0| / E0
// seen, with V the energy stored in the overlaps (potential law), and sets *gain to
// (K + U_beam - E0) / E0 at the end and *stored to the largest V / E0 seen.
double contact_energy_error(ContactLaw law, double dt, double* gain, double* stored) {
  PhysicsDef def;
  def.breaking_enabled = false;
  def.contact_law = law;
  def.dt = dt;
  World world(small_disc_model(16, 5), def);
  kick_randomly(world, 11);
  const double e0 = world.energies().total();
  const int steps = static_cast<int>(std::lround(5e-3 / dt));
  double worst = 0;
  *stored = 0;
  for (int s = 0; s < steps; ++s) {
    world.step();
    if (s % 100 == 99) {
      const Energies e = world.energies();
      const double v = law == ContactLaw::kPotential ? world.contact_energy() : 0.0;
      const double error = std::abs(e.kinetic() + e.beam + v - e0) / e0;
      if (law == ContactLaw::kPotential && !(error <= worst)) worst = error;  // keeps a NaN
      if (!std::isfinite(e.kinetic())) return INFINITY;
      *stored = std::max(*stored, v / e0);
    }
  }
  const Energies e = world.energies();
  *gain = (e.kinetic() + e.beam - e0) / e0;
  return worst;
}

// The potential contact law conserves K + U_beam + V (V computed from the state, not integrated):
// measured 1.7e-4 over 5 ms at dt = 1e-6 s and 8.8e-6 at dt = 2.5e-7 s (the stiffness of an
// overlap switches on and off, so the Gear step loses its 5th order here). The paper's law on
// the same solid gains kinetic plus beam energy steadily: measured +8.6 % of the input in 5 ms
// (docs/model.md#contact-law); a gain above 2 % is asserted, since the law is the paper's.
TEST(World, PotentialContactLawConservesEnergy) {
  double gain = 0, gain_fine = 0, gain_paper = 0, stored = 0, unused = 0;
  const double error = contact_energy_error(ContactLaw::kPotential, 1e-6, &gain, &stored);
  const double error_fine = contact_energy_error(ContactLaw::kPotential, 2.5e-7, &gain_fine, &unused);
  contact_energy_error(ContactLaw::kPaper, 1e-6, &gain_paper, &unused);
  std::printf(
      "potential law: |K + U + V - E0| / E0 <= %.2e at dt = 1e-6 s, %.2e at 2.5e-7 s; largest V / E0 %.3f; "
      "K + U_beam change over 5 ms: %+.3e (potential, energy moves into V), %+.3e (paper law)\n",
      error, error_fine, stored, gain, gain_paper);
  EXPECT_LT(error, 2e-3);  // also fails on NaN
  EXPECT_LT(error_fine, error / 8);
  EXPECT_GT(stored, 1e-2);  // the overlaps do engage (largest stored V printed above)
  EXPECT_GT(gain_paper, 0.02);
}

// The same model and initial state give bit-identical states.
TEST(World, Deterministic) {
  PhysicsDef def;
  World a(small_disc_model(16, 2), def), b(small_disc_model(16, 2), def);
  kick_randomly(a, 4);
  kick_randomly(b, 4);
  for (int s = 0; s < 300; ++s) {
    a.step();
    b.step();
  }
  EXPECT_EQ(a.state().x[0], b.state().x[0]);
  EXPECT_EQ(a.state().y[0], b.state().y[0]);
  EXPECT_EQ(a.state().phi[0], b.state().phi[0]);
  EXPECT_EQ(a.state().beam_intact, b.state().beam_intact);
}

// A lattice at rest stays at rest: touching neighbours give no force (no spurious overlap).
TEST(World, SolidAtRestStaysAtRest) {
  World world(small_disc_model(16, 3), PhysicsDef{});
  world.initialize();
  for (int s = 0; s < 100; ++s) world.step();
  // Round-off of l - l0 (~1e-16 cm) leaves ~1e-20 erg; the explosion puts in 5e9 erg.
  EXPECT_LT(world.energies().total(), 1e-12);
  EXPECT_EQ(world.contact_count(), 0);
  EXPECT_EQ(world.intact_beam_count(), world.model().beam_count);
}

// The stability estimate is at least the stiffest beam's longitudinal two-body frequency, its
// upper bound is above its lower one, and it separates the paper's dt from 10x that dt.
TEST(World, StabilityEstimateBracketsLongitudinalMode) {
  Model model = small_disc_model(16, 3);
  World world(model, beams_only(1e-6));
  const Stability s = world.stability();
  EXPECT_GT(s.omega_lower, 0);
  EXPECT_GE(s.omega_upper, s.omega_lower);
  // Longitudinal mode of the stiffest beam is a lower bound of the element maximum:
  // omega^2 = alpha (1/m_i + 1/m_j).
  double longitudinal = 0;
  for (int b = 0; b < model.beam_count; ++b)
    longitudinal =
        std::max(longitudinal,
                 std::sqrt(model.beam[b].alpha * (1 / model.mass[model.beam_i[b]] + 1 / model.mass[model.beam_j[b]])));
  EXPECT_GE(s.omega_lower, longitudinal * (1 - 1e-12));
  // The paper's dt is inside the Gear limit; 10x dt is not.
  EXPECT_LT(s.upper_omega_dt(), kGearStableOmegaDt);
  world.set_physics(beams_only(1e-5));
  EXPECT_GT(world.stability().lower_omega_dt(), kGearStableOmegaDt);
}

// With no interactions, polygons move with constant velocity and spin, exactly (Gear is exact
// for polynomials up to 5th order in t).
TEST(World, FreeMotionIsExact) {
  PhysicsDef def;
  def.beams_enabled = false;
  def.contacts_enabled = false;
  World world(small_disc_model(16, 3), def);
  world.set_velocity(0, Vec2(-3000, 250), 10);
  world.initialize();
  const Vec2 x0 = world.position(0);
  for (int s = 0; s < 1000; ++s) world.step();
  EXPECT_NEAR(world.position(0).x(), x0.x() - 3000 * 1e-3, 1e-11);
  EXPECT_NEAR(world.position(0).y(), x0.y() + 250 * 1e-3, 1e-11);
  EXPECT_NEAR(world.angle(0), 10 * 1e-3, 1e-13);
}

}  // namespace
}  // namespace fragsim

namespace fragsim {
namespace {

// Two unit squares sharing a side, one beam between them (l0 = 1 cm, S = 1 cm).
World two_squares(const PhysicsDef& def) {
  Tessellation t;
  t.cells = {{Vec2(-1, -0.5), Vec2(0, -0.5), Vec2(0, 0.5), Vec2(-1, 0.5)},
             {Vec2(0, -0.5), Vec2(1, -0.5), Vec2(1, 0.5), Vec2(0, 0.5)}};
  t.cell_x = {0, 1};
  t.cell_y = {0, 0};
  t.on_boundary = {1, 1};
  t.sides = {{0, 1, Vec2(0, -0.5), Vec2(0, 0.5)}};
  return World(build_model(t, 5.0, 5e9, 1e10, 1.0), def);
}

// One step of a beam held at a given strain and end rotation. The Gear terms beyond position
// are zero, so the predicted state (where breaking is evaluated) is exactly the one set.
// The beam after that step: intact, and the breaking ratio the world reports for it.
struct BeamAfterStep {
  bool intact;
  double ratio;
};
BeamAfterStep after_one_step(double strain, double rotation_i, BreakMode mode) {
  PhysicsDef def;
  def.contacts_enabled = false;
  def.break_mode = mode;
  World world = two_squares(def);
  State& s = world.mutable_state();
  s.x[0][1] = s.x[0][0] + 1.0 * (1 + strain);
  s.phi[0][0] = rotation_i;
  world.step();
  return {world.state().beam_intact[0] != 0, world.beam_ratio()[0]};
}

bool breaks_after_one_step(double strain, double rotation_i, BreakMode mode) {
  return !after_one_step(strain, rotation_i, mode).intact;
}

// Fragmentation issue acceptance: a single beam breaks by pure stretching and by pure bending
// exactly at the threshold (t_eps = 3 %, t_theta = 4 deg), and in stretch mode a compressed
// beam never breaks.
TEST(World, SingleBeamBreaksAtThresholds) {
  const double t_eps = 0.03, t_theta = 4 * M_PI / 180;
  EXPECT_TRUE(breaks_after_one_step(t_eps * (1 + 1e-9), 0, BreakMode::kStretch));
  EXPECT_FALSE(breaks_after_one_step(t_eps * (1 - 1e-9), 0, BreakMode::kStretch));
  // Pure bending: strain 0, so only mode "all" may break it.
  EXPECT_TRUE(breaks_after_one_step(0, t_theta * (1 + 1e-9), BreakMode::kAll));
  EXPECT_FALSE(breaks_after_one_step(0, t_theta * (1 - 1e-9), BreakMode::kAll));
  EXPECT_FALSE(breaks_after_one_step(0, 2 * t_theta, BreakMode::kStretch));
  // Compressed and bent far beyond the thresholds: never in stretch mode, at once in mode all.
  EXPECT_FALSE(breaks_after_one_step(-0.2, 3 * t_theta, BreakMode::kStretch));
  EXPECT_TRUE(breaks_after_one_step(-0.2, 3 * t_theta, BreakMode::kAll));
}

// The ratio the world reports (and the renderer colours by) counts as the mode does: a compressed
// beam bent to 0.8 t_theta reads 0.8 plus its stretch term in mode all, 0 in mode stretch, where it
// cannot break; a stretched one reads the same in both.
TEST(World, ReportedRatioCountsAsTheModeDoes) {
  const double t_eps = 0.03, t_theta = 4 * M_PI / 180;
  auto ratio_after_one_step = [&](double strain, double rotation_i, BreakMode mode) {
    const BeamAfterStep beam = after_one_step(strain, rotation_i, mode);
    EXPECT_TRUE(beam.intact);
    return beam.ratio;
  };
  const double compressed = 0.8 + (0.01 / t_eps) * (0.01 / t_eps);
  EXPECT_NEAR(ratio_after_one_step(-0.01, 0.8 * t_theta, BreakMode::kAll), compressed, 1e-9);
  EXPECT_EQ(ratio_after_one_step(-0.01, 0.8 * t_theta, BreakMode::kStretch), 0.0);
  const double stretched = ratio_after_one_step(0.01, 0.5 * t_theta, BreakMode::kStretch);
  EXPECT_NEAR(stretched, 0.5 + (0.01 / t_eps) * (0.01 / t_eps), 1e-9);
  EXPECT_EQ(stretched, ratio_after_one_step(0.01, 0.5 * t_theta, BreakMode::kAll));
}

// A broken beam's elastic energy is counted as dissipated and the event is recorded.
TEST(World, BreakRecordsEventAndEnergy) {
  PhysicsDef def;
  def.contacts_enabled = false;
  World world = two_squares(def);
  State& s = world.mutable_state();
  s.x[0][1] = s.x[0][0] + 1.05;
  const double expected = 0.5 * world.model().beam[0].alpha * 0.05 * 0.05;  // U = 1/2 alpha (l - l0)^2
  world.step();
  ASSERT_EQ(world.last_breaks().size(), 1u);
  const BreakEvent& e = world.last_breaks()[0];
  EXPECT_EQ(e.beam, 0);
  EXPECT_NEAR(e.strain, 0.05, 1e-12);
  EXPECT_NEAR(e.stretch_term, (0.05 / 0.03) * (0.05 / 0.03), 1e-9);
  EXPECT_NEAR(world.energies().broken, expected, 1e-9 * expected);
  EXPECT_EQ(world.energies().beam, 0.0);
  EXPECT_EQ(world.intact_beam_count(), 0);
}

}  // namespace
}  // namespace fragsim

namespace fragsim {
namespace {

// A world for the determinism tests: the parallel grain lowered so that every phase really runs
// split over the threads, the force pass's block set, and a violent kick (4e3 cm/s, seeded) so
// that beams break and polygons collide within a few hundred steps.
void kick(World* world, uint64_t seed) {
  Random rng(seed);
  for (int k = 0; k < world->model().polygon_count; ++k)
    world->set_velocity(k, Vec2(4e3 * (rng.uniform() - 0.5), 4e3 * (rng.uniform() - 0.5)), 0);
  world->initialize();
}

std::unique_ptr<World> kicked_world(const Model& model, const PhysicsDef& def, int threads, int block, uint64_t seed,
                                    int grain = 8) {
  auto world = std::make_unique<World>(model, def, threads);
  world->set_parallel_grain(grain);
  world->set_force_block(block);
  kick(world.get(), seed);
  return world;
}

// A kicked world after `steps` steps: its state hash, and what it ran with and came to.
struct KickedRun {
  uint64_t hash;
  int threads, contacts, intact_beams, lane_pairs, lane_beams;
};
KickedRun run_kicked(const Model& model, const PhysicsDef& def, int threads, int block, uint64_t seed, int steps,
                     int grain = 8) {
  const auto world = kicked_world(model, def, threads, block, seed, grain);
  for (int s = 0; s < steps; ++s) world->step();
  return {state_hash(world->state()), world->thread_count(),    world->contact_count(),
          world->intact_beam_count(), world->lane_pair_count(), world->lane_beam_count()};
}

// Performance issue acceptance: the state after N steps is bit-identical with 1 and 2 threads
// (and 3: uneven ranges), on a breaking explosion with contacts, with the parallel grain lowered
// so that every phase really runs split over the threads.
TEST(World, BitIdenticalAcrossThreadCounts) {
  LatticeDef lattice;
  lattice.diameter = 24;
  const Model model = build_model(build_lattice(lattice), 5.0, 5e9, 1e10, lattice.cell);
  for (ContactLaw law : {ContactLaw::kPaper, ContactLaw::kPotential}) {
    std::vector<uint64_t> hashes;
    // The force pass's blocks (1 polygon: every pair's own block; 5; the default 256, more
    // than a thread's range here) must not change the results either.
    for (int threads : {1, 2, 3})
      for (int block : {1, 5, 256}) {
        PhysicsDef def;
        def.contact_law = law;
        const KickedRun run = run_kicked(model, def, threads, block, 5, 400);
        ASSERT_EQ(run.threads, threads);
        EXPECT_LT(run.intact_beams, model.beam_count);  // something broke
        EXPECT_GT(run.contacts, 0);
        hashes.push_back(run.hash);
      }
    for (size_t k = 1; k < hashes.size(); ++k) EXPECT_EQ(hashes[0], hashes[k]) << "run " << k;
  }
}

// The vector lanes (AVX-512) clip the bonded neighbours (sim/clip_lanes.h), evaluate the beams
// (sim/beam_lanes.h), step the Gear integrator (sim/gear_lanes.h), make the geometry
// (sim/geometry_lanes.h) and test the other pairs' separation (sim/separation_lanes.h) with the
// scalar code's arithmetic: a breaking run steps bit for bit as with them off.
TEST(World, LanesStepAsTheScalarCode) {
  if (!lanes_available()) GTEST_SKIP() << "this CPU has no AVX-512: the lanes take no pair";
  LatticeDef lattice;
  lattice.diameter = 24;
  const Model model = build_model(build_lattice(lattice), 5.0, 5e9, 1e10, lattice.cell);
  PhysicsDef def;
  const KickedRun on = run_kicked(model, def, 2, 256, 5, 400);
  set_lanes_enabled(false);
  const KickedRun off = run_kicked(model, def, 2, 256, 5, 400);
  set_lanes_enabled(true);
  EXPECT_LT(on.intact_beams, model.beam_count);  // something broke
  EXPECT_GT(on.contacts, 0);
  // The lanes really clipped pairs (most of the contacts), and none with them off.
  EXPECT_GT(on.lane_pairs, on.contacts / 2);
  EXPECT_EQ(off.lane_pairs, 0);
  // And most of the intact beams (those that may break go to the scalar code).
  EXPECT_GT(on.lane_beams, on.intact_beams / 2);
  EXPECT_EQ(off.lane_beams, 0);
  EXPECT_EQ(on.hash, off.hash);
  EXPECT_EQ(on.contacts, off.contacts);
  EXPECT_EQ(on.intact_beams, off.intact_beams);
}

// Broken beams leave the per-polygon sums (World::build_incidences): a world taken back to a
// state with more intact beams must sum them again. A breaking run saved at step 150, stepped on
// to 400, restored to step 150 and stepped to 400 again ends in the same state; so does a fresh
// world restored to step 150; so does the world after reset() and the same kick (every beam
// intact again); and a state whose beams are mended through mutable_state() steps as the same
// state restored into a fresh world. With the contacts on and off (the beams alone: no pair list
// whose rebuild would rebuild the lists anyway).
TEST(World, RestoreToMoreIntactBeamsStepsAsBefore) {
  LatticeDef lattice;
  lattice.diameter = 16;
  const Model model = build_model(build_lattice(lattice), 5.0, 5e9, 1e10, lattice.cell);
  for (const bool contacts : {true, false}) {
    SCOPED_TRACE(contacts ? "contacts on" : "contacts off");
    PhysicsDef def;
    def.contacts_enabled = contacts;
    const auto world = kicked_world(model, def, 2, 256, 5);
    for (int s = 0; s < 150; ++s) world->step();
    const State saved = world->state();
    const World::Counters counters = world->counters();
    const int intact_saved = world->intact_beam_count();
    for (int s = 150; s < 400; ++s) world->step();
    const uint64_t once = state_hash(world->state());
    EXPECT_LT(world->intact_beam_count(), intact_saved);  // beams broke after the save
    world->restore(saved, counters);
    for (int s = 150; s < 400; ++s) world->step();
    EXPECT_EQ(state_hash(world->state()), once);
    World fresh(model, def, 1);
    fresh.restore(saved, counters);
    for (int s = 150; s < 400; ++s) fresh.step();
    EXPECT_EQ(state_hash(fresh.state()), once);
    // reset() and the same kick: the run from the start again.
    world->reset();
    kick(world.get(), 5);
    for (int s = 0; s < 400; ++s) world->step();
    EXPECT_EQ(state_hash(world->state()), once);
    // Every beam mended in place, against the same state restored into a fresh world.
    State mended = world->state();
    std::fill(mended.beam_intact.begin(), mended.beam_intact.end(), 1);
    std::fill(world->mutable_state().beam_intact.begin(), world->mutable_state().beam_intact.end(), 1);
    World other(model, def, 1);
    other.restore(mended, world->counters());
    for (int s = 0; s < 100; ++s) world->step(), other.step();
    EXPECT_EQ(state_hash(world->state()), state_hash(other.state()));
  }
}

// The same with the contacts off (beams alone) and with them switched on halfway through (the
// force pass's first partners then come from the beams, then from the first pair list).
TEST(World, BitIdenticalAcrossThreadCountsWithContactsSwitched) {
  LatticeDef lattice;
  lattice.diameter = 16;
  const Model model = build_model(build_lattice(lattice), 5.0, 5e9, 1e10, lattice.cell);
  std::vector<uint64_t> hashes;
  for (int threads : {1, 2, 3})
    for (int block : {1, 256}) {
      PhysicsDef def;
      def.contacts_enabled = false;
      const auto kicked = kicked_world(model, def, threads, block, 9);
      World& world = *kicked;
      ASSERT_EQ(world.thread_count(), threads);
      for (int s = 0; s < 150; ++s) world.step();
      EXPECT_LT(world.intact_beam_count(), model.beam_count);  // something broke
      def.contacts_enabled = true;
      world.set_physics(def);
      for (int s = 0; s < 150; ++s) world.step();
      EXPECT_GT(world.contact_count(), 0);
      hashes.push_back(state_hash(world.state()));
    }
  for (size_t k = 1; k < hashes.size(); ++k) EXPECT_EQ(hashes[0], hashes[k]) << "run " << k;
}

// Switching a force off leaves its slots in the sums (the pair list is kept): they must hold
// zeros, so that the world steps exactly as a fresh world without that force, restored from the
// same state. Then both switch it back on (the first world keeps its old pair list, the fresh one
// builds one: any valid list gives the same forces). Fails if set_physics does not zero them.
TEST(World, SwitchingAForceOffStepsAsAFreshWorldWithoutIt) {
  LatticeDef lattice;
  lattice.diameter = 16;
  const Model model = build_model(build_lattice(lattice), 5.0, 5e9, 1e10, lattice.cell);
  for (bool contacts_off : {true, false})
    for (int threads : {1, 2}) {
      PhysicsDef def;
      const auto kicked = kicked_world(model, def, threads, 256, 11);
      World& world = *kicked;
      for (int s = 0; s < 100; ++s) world.step();
      ASSERT_GT(world.contact_count(), 0);
      PhysicsDef off = def;
      (contacts_off ? off.contacts_enabled : off.beams_enabled) = false;
      world.set_physics(off);
      World fresh(model, off, threads);
      fresh.set_parallel_grain(8);
      fresh.restore(world.state(), world.counters());
      for (int s = 0; s < 100; ++s) world.step(), fresh.step();
      EXPECT_EQ(state_hash(world.state()), state_hash(fresh.state())) << "off, threads " << threads;
      world.set_physics(def);
      fresh.set_physics(def);
      for (int s = 0; s < 100; ++s) world.step(), fresh.step();
      EXPECT_EQ(state_hash(world.state()), state_hash(fresh.state())) << "on again, threads " << threads;
      EXPECT_GT(world.contact_count(), 0);
    }
}

// A solid so small that a pair reaches further than a thread's range (the force pass makes
// each range's first pair_reach_ polygons before the pass: here they span the whole range and
// reach into the range after the next): 6 threads, the same state as on one.
TEST(World, BitIdenticalWhenPairsReachPastTheNextRange) {
  LatticeDef lattice;
  lattice.diameter = 6;
  const Model model = build_model(build_lattice(lattice), 5.0, 5e9, 1e10, lattice.cell);
  const int threads = 6;
  int span = 0;  // every beam joins a candidate pair, so the pairs reach at least this far
  for (int b = 0; b < model.beam_count; ++b) span = std::max(span, model.beam_j[b] - model.beam_i[b]);
  ASSERT_GT(span, model.polygon_count / threads + 1) << "the case is not exercised";
  std::vector<uint64_t> hashes;
  for (int t : {1, threads})
    for (int block : {1, 256}) {
      const KickedRun run = run_kicked(model, PhysicsDef{}, t, block, 13, 300, 1);
      ASSERT_EQ(run.threads, t);
      EXPECT_GT(run.contacts, 0);
      hashes.push_back(run.hash);
    }
  for (size_t k = 1; k < hashes.size(); ++k) EXPECT_EQ(hashes[0], hashes[k]) << "run " << k;
}

// The force pass walks beams in (i, j) order with i < j (the lattice's order); a model that
// breaks it is refused, not silently mis-summed.
TEST(World, RefusesBeamsOutOfOrder) {
  LatticeDef lattice;
  lattice.diameter = 8;
  Model model = build_model(build_lattice(lattice), 5.0, 5e9, 1e10, lattice.cell);
  ASSERT_GE(model.beam_count, 2);
  EXPECT_NO_THROW(World(model, PhysicsDef{}, 1));
  Model swapped = model;
  std::swap(swapped.beam_i[0], swapped.beam_j[0]);
  EXPECT_THROW(World(swapped, PhysicsDef{}, 1), std::invalid_argument);
  Model reversed = model;
  for (auto* v : {&reversed.beam_i, &reversed.beam_j}) std::swap((*v)[0], (*v)[1]);
  EXPECT_THROW(World(reversed, PhysicsDef{}, 1), std::invalid_argument);
}

}  // namespace
}  // namespace fragsim
