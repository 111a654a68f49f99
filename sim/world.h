// SPDX-License-Identifier: GPL-3.0-or-later
// The simulator: a constant Model, the changing State, and one step() made of named phases.
//
// step() phases, what each reads and writes:
//   predict     reads/writes the Gear derivatives (Pascal-triangle predictor)
//   broad phase reads centroids and bounding radii; writes candidate pairs
//   geometry    reads predicted x, y, phi; writes each polygon's cos and sin of phi,
//               world-frame vertices and bounding box
//   contacts    reads vertices and candidate pairs; writes each pair's overlap force/torques;
//               counts contacts
//   beams       reads predicted x, y, phi and beam_intact; writes each beam's force/torques,
//               strain, angles and breaking ratio; breaks beams (if enabled)
//   accumulate  sums each polygon's pair and beam forces in a fixed order
//   plate       (when set) reads predicted x, y, phi and velocities; adds the plate's contact
//               forces to the sums, polygon by polygon in id order (sim/plate.h)
//   correct     reads forces; writes the Gear derivatives (corrector)
// Geometry (with contacts on), contacts, beams and accumulate run as one pass, interleaved block
// by block of polygons (see force_pass in world.cpp), so that a block's data is still in the
// cache for the next of them. Each phase is timed into `profile()`; the interleaved four share
// out the pass's wall time as the calling thread spent it (exact on one thread).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "sim/beam.h"
#include "sim/broad_phase.h"
#include "sim/contact.h"
#include "sim/gear.h"
#include "sim/model.h"
#include "sim/plate.h"

namespace fragsim {

// Switches and parameters of the dynamics (b2-style definition with the paper's defaults).
struct PhysicsDef {
  double dt = 1e-6;  // s, time step
  bool beams_enabled = true;
  bool contacts_enabled = true;
  ContactLaw contact_law = ContactLaw::kPaper;  // sim/contact.h
  bool breaking_enabled = true;
  BreakMode break_mode = BreakMode::kStretch;
  double t_eps = 0.03;                // stretching threshold (fraction)
  double t_theta = 4.0 * M_PI / 180;  // bending threshold (rad)
  bool damping_enabled = false;
  double contact_damping_ratio = 0.0;  // fraction of critical damping of the overlap spring
  double beam_damping_ratio = 0.0;     // fraction of critical damping of the beam's stretch
};

// Changing state. Gear scaled derivatives r_k = dt^k/k! d^k r/dt^k, k = 0..5.
struct State {
  double dt = 0;    // s, the step the scaled derivatives refer to
  double time = 0;  // s
  int64_t step = 0;
  GearArrays x, y, phi;              // [6][polygon_count]: cm, cm, rad (scaled)
  std::vector<uint8_t> beam_intact;  // [beam_count]: 1 intact, 0 broken
};

struct Energies {
  double translational = 0;  // erg, sum 1/2 m v^2
  double rotational = 0;     // erg, sum 1/2 I omega^2
  double beam = 0;           // erg, elastic energy of intact beams
  double contact_work = 0;   // erg, work done against overlap forces since the start
  double broken = 0;         // erg, elastic energy of beams at the step they broke
  double kinetic() const { return translational + rotational; }
  double total() const { return translational + rotational + beam + contact_work + broken; }
};

struct BreakEvent {
  int64_t step;
  double time;  // s
  int beam;
  double strain, theta_i, theta_j;  // at breaking (rad)
  double stretch_term, bend_term;   // (eps/t_eps)^2 and max|theta|/t_theta
  Vec2 position;                    // cm, midpoint of the two centroids
};

// Per-phase wall time, seconds, accumulated over steps.
struct StepProfile {
  double predict = 0, geometry = 0, broad_phase = 0, contacts = 0, beams = 0, accumulate = 0, correct = 0;
  int64_t broad_phase_rebuilds = 0;
  double total() const { return predict + geometry + broad_phase + contacts + beams + accumulate + correct; }
};

// Stability estimate (docs/model.md#stability): omega*dt of the stiffest mode.
struct Stability {
  double omega_lower = 0;  // 1/s, largest single-element frequency: a lower bound of the true max
  double omega_upper = 0;  // 1/s, node-sum bound: an upper bound of the true max
  double dt = 0;
  double lower_omega_dt() const { return omega_lower * dt; }
  double upper_omega_dt() const { return omega_upper * dt; }
};
// Largest omega*dt accepted. The 6-value Gear corrector with c0 = 3/20 amplifies an oscillator
// by rho > 1 per step; at 0.3 the amplitude grows < 5 % over 10^4 steps, at 0.45 it e-folds
// within 10^4 steps (tests/test_gear.cpp: Gear.StabilityLimit).
inline constexpr double kGearStableOmegaDt = 0.3;

// 64-bit FNV-1a hash of the whole state (Gear derivatives, beam flags, time, step).
uint64_t state_hash(const State& state);

class World {
 public:
  // threads: worker threads of the step (<= 0: all cores). Results are bit-identical for any
  // thread count (sim/parallel.h).
  World(Model model, const PhysicsDef& def, int threads = 1);
  ~World();
  World(World&&) = delete;

  // Positions from the model, zero velocities, all beams intact.
  void reset();
  void set_velocity(int polygon, const Vec2& v, double omega);
  // Kinematic driving along y (uniaxial loading): the listed polygons' y velocity is prescribed,
  // rising linearly from 0 to `speed` (cm/s, signed) over `ramp_time` (s) and constant after;
  // their x and angle stay free. The y force the rest of the solid exerts on each group is
  // available from driven_force_y(group) after every step.
  void drive_y(const std::vector<int>& polygons, double speed, double ramp_time);
  int driven_group_count() const { return static_cast<int>(driven_.size()); }
  double driven_force_y(int group) const;  // dyn
  // Evaluates forces at the current state and sets the Gear acceleration terms. Call after
  // setting initial velocities and before the first step.
  void initialize();
  void step();

  const Model& model() const { return model_; }
  const std::shared_ptr<const Model>& shared_model() const { return shared_model_; }
  const PhysicsDef& physics() const { return def_; }
  const State& state() const { return state_; }
  // The state, to change in place. A change to beam_intact takes effect at the next step, which
  // rebuilds the per-polygon sums' lists (the broken beams are left out of them); ask again for
  // each change rather than keep the reference across steps.
  State& mutable_state() {
    incidences_stale_ = true;
    return state_;
  }
  void set_physics(const PhysicsDef& def);

  Vec2 position(int k) const { return Vec2(state_.x[0][k], state_.y[0][k]); }
  double angle(int k) const { return state_.phi[0][k]; }
  Vec2 velocity(int k) const { return Vec2(state_.x[1][k], state_.y[1][k]) / state_.dt; }
  double angular_velocity(int k) const { return state_.phi[1][k] / state_.dt; }

  // From the last force evaluation, [beam_count]:
  const std::vector<double>& beam_strain() const { return beam_strain_; }
  const std::vector<double>& beam_theta_i() const { return beam_theta_i_; }
  const std::vector<double>& beam_theta_j() const { return beam_theta_j_; }
  // The breaking ratio as it counts under breaking.mode (0 for compressed beams in mode stretch:
  // counted_ratio in sim/beam.h).
  const std::vector<double>& beam_ratio() const { return beam_ratio_; }
  int intact_beam_count() const { return intact_beams_; }
  int contact_count() const { return contact_count_; }  // pairs and polygons on the plate
  // The bonded neighbours whose overlap the contact lanes clipped, eight at a time, at the last
  // force evaluation (sim/clip_lanes.h; 0 without AVX-512 or with the lanes off).
  int lane_pair_count() const { return lane_pair_count_; }
  // The beams the beam lanes evaluated, eight at a time, at the last force evaluation
  // (sim/beam_lanes.h; 0 without AVX-512, with the lanes off or with beam damping).
  int lane_beam_count() const { return lane_beam_count_; }
  // The rigid frictionless plate (sim/plate.h), a contact partner of every polygon whether or not
  // contacts.enabled (which switches the pairs); none by default. Its work counts in contact_work,
  // its energy in contact_energy(), its contacts in contact_count() and the stability estimate.
  void set_plate(const Plate& plate);
  const std::optional<Plate>& plate() const { return plate_; }
  int plate_contact_count() const { return plate_contacts_; }
  int thread_count() const;
  // Loops with fewer items than this per thread run on one thread (tests lower it to exercise
  // the threads on small solids).
  void set_parallel_grain(int items) { grain_ = items > 0 ? items : 1; }
  // Polygons per block of the force pass (world.cpp, force_pass). The results do not depend on
  // it (tests vary it); the default keeps a block's data within a core's L2 cache.
  void set_force_block(int polygons) { force_block_ = polygons > 0 ? polygons : 1; }
  // Breaks of the last step.
  const std::vector<BreakEvent>& last_breaks() const { return last_breaks_; }

  // Running sums kept outside State (checkpointed with it).
  struct Counters {
    double contact_work = 0;   // erg
    double broken_energy = 0;  // erg
  };
  Counters counters() const { return {contact_work_, broken_energy_}; }
  // Continues from a saved state (a checkpoint of this same model): the next step() gives
  // bit-for-bit what the uninterrupted run gave.
  void restore(const State& state, const Counters& counters);

  // Energies of the current (corrected) state.
  Energies energies() const;
  // Elastic energy stored in the overlaps at the current state, sum of Y A^2 / (2 L_c h) (the
  // potential contact law; NaN under the paper's law, which has no potential). Under the
  // potential law and without damping it equals Energies::contact_work up to the integration
  // error (contained pairs keep the paper's force and count no energy).
  double contact_energy() const;
  Stability stability() const;
  const StepProfile& profile() const { return profile_; }

  // World-frame vertices of polygon k at the current positions (out has vertex_count(k) room).
  void world_vertices(int k, Vec2* out) const;

 private:
  // Per-pair (contact) and per-beam results of a force evaluation: the force on j (on i it is
  // the negative) and the torques, indexed by Incidence::is_i: torque[1] on i, torque[0] on j.
  // Written by the parallel phases, summed per polygon in a fixed order by sum_polygon().
  // Zero for an inactive contact or a broken beam, so that the sum adds every contact's
  // incidence without a branch (a broken beam's incidences are left out: build_incidences).
  struct PairForce {
    double fx = 0, fy = 0;
    double torque[2] = {0, 0};
  };
  // Polygon k's share of a pair or beam: its slot in forces_, and whether k is its i (1) or j (0) end.
  struct Incidence {
    int slot;
    int is_i;
  };

  void geometry_range(int64_t begin, int64_t end);
  void update_pairs();
  void force_pass();  // geometry, contacts, beams and the per-polygon sums, block by block (world.cpp)
  struct RangeCounts {
    int active = 0, intact = 0, broke = 0;  // overlapping pairs, intact and broken beams
    int lanes = 0;                          // pairs the contact lanes clipped (clip_lanes.h)
    int lane_beams = 0;                     // beams the beam lanes evaluated (beam_lanes.h)
  };
  RangeCounts force_range(int64_t begin, int64_t end, double* stage);  // one thread's share of force_pass
  int contact_block(size_t* h, size_t* q, int z, int* lanes);
  int clip_candidates(const int* candidates, int count, bool bonded, int* lanes);
  void beam_block(int* next, int z, int* intact, int* broke, int* lanes);
  void sum_polygon(int k);
  void build_incidences();
  void drop_beam_incidences(int b);
  void update_first_partners();
  void collect_breaks();
  void predict();
  void correct();
  void evaluate_forces();
  template <typename Body>
  void parallel(int64_t n, Body body);

  std::shared_ptr<const Model> shared_model_;  // shared with snapshots (constant)
  const Model& model_;
  PhysicsDef def_;
  State state_;
  StepProfile profile_;
  BroadPhase broad_phase_;
  std::unique_ptr<class ThreadPool> pool_;
  int64_t grain_ = 2048;
  int64_t force_block_ = 256;

  // Scratch of the step, reused.
  std::vector<Vec2> vertices_;  // world-frame vertices, laid out as model_.local_vertices
  std::vector<double> box_min_x_, box_min_y_, box_max_x_, box_max_y_;  // [polygon_count] cm
  std::vector<double> cos_phi_, sin_phi_;  // [polygon_count] of the predicted angle (geometry_range)
  std::vector<double> beam_touch_limit_;   // [beams] cm^2, touching tolerance of the bonded pair's test
  std::vector<double> beam_reach_j_;       // [beams] cm^2, the clipper's first_edge_reach of j's common-side edge
  // Verlet pair list: pairs whose bounding circles come within 2 * pair_margin_, rebuilt when
  // the two largest displacements since the last build add up to more than that.
  std::vector<CandidatePair> pairs_;
  std::vector<int> pair_beam_;                               // [pairs] beam between the pair, -1 if none
  std::vector<int8_t> pair_hint_i_, pair_hint_j_;            // [pairs] edges of i and j on their common side, or -1
  std::vector<int> hinted_pairs_, plain_pairs_;              // pairs with / without a common side's edges
  int pair_reach_ = 0;                                       // largest j - i over the pairs (force_pass)
  std::vector<int> contact_candidates_;                      // [pairs] scratch: the pairs that may overlap, per chunk
  std::vector<double> pair_reference_x_, pair_reference_y_;  // positions at the last build
  double pair_margin_ = 0;                                   // cm
  bool pairs_valid_ = false;
  // The pairs' and beams' results: the contacts' slots [0, beam_slot0_), then the beams'.
  std::vector<PairForce> forces_;  // [pairs + beams]
  int beam_slot0_ = 0;             // the pairs of the last build (0 before the first)
  // Each polygon's incidences: its contacts in pair order, then its beams in beam order.
  std::vector<int> incidence_start_;  // [polygon_count + 1] CSR into incidence_
  std::vector<Incidence> incidence_;
  bool incidences_stale_ = false;   // mutable_state() was called: rebuild them before the next force pass
  std::vector<int> incidence_end_;  // [polygon_count] end of k's list (broken beams dropped since the CSR was built)
  std::vector<uint8_t> contact_active_;             // [pairs]
  std::vector<double> contact_power_pair_;          // [pairs] erg/s
  std::vector<uint8_t> beam_broke_;                 // [beams] broke at this evaluation
  std::vector<double> beam_energy_;                 // [beams] erg, at this evaluation
  std::vector<double> force_x_, force_y_, torque_;  // [polygon_count] dyn, dyn, dyn cm
  std::vector<int> first_partner_;                  // [polygon_count] smallest i over its pairs and beams
  std::vector<int> late_polygons_;                  // force_pass scratch: summed after the pass
  std::mutex late_mutex_;
  std::vector<double> beam_strain_, beam_theta_i_, beam_theta_j_, beam_ratio_;
  std::vector<Vec2> beam_direction0_;  // unit vector of psi0
  std::vector<BreakEvent> last_breaks_;
  struct DrivenGroup {
    std::vector<int> polygons;
    std::vector<double> start_y;  // cm, y at t = 0
    double speed = 0, ramp_time = 0;
  };
  std::vector<DrivenGroup> driven_;
  void apply_driving();
  int intact_beams_ = 0;
  int contact_count_ = 0;
  int lane_pair_count_ = 0;
  int lane_beam_count_ = 0;
  std::optional<Plate> plate_;
  std::vector<int> plate_candidates_;  // scratch of the plate pass
  int plate_contacts_ = 0;
  double contact_power_ = 0;  // erg/s, power of overlap forces at the last evaluation
  double contact_work_ = 0;   // erg
  double broken_energy_ = 0;  // erg
};

}  // namespace fragsim
