// SPDX-License-Identifier: GPL-3.0-or-later
// Sections: construction and state | step phases | diagnostics (energies, stability).
#include "sim/world.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "sim/beam_lanes.h"
#include "sim/clip_lanes.h"
#include "sim/contact.h"
#include "sim/gear_lanes.h"
#include "sim/geometry_lanes.h"
#include "sim/parallel.h"

namespace fragsim {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// f with its sign bit flipped where flip is 1 << 63 (f or -f, exactly), without a branch.
inline double flip_sign(double f, uint64_t flip) {
  uint64_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  bits ^= flip;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

}  // namespace

// ---------------------------------------------------------------- construction and state

World::World(Model model, const PhysicsDef& def, int threads)
    : shared_model_(std::make_shared<const Model>(std::move(model))),
      model_(*shared_model_),
      def_(def),
      pool_(std::make_unique<ThreadPool>(threads)) {
  const int n = model_.polygon_count, m = model_.beam_count;
  vertices_.resize(model_.local_vertices.size());
  for (auto* box : {&box_min_x_, &box_min_y_, &box_max_x_, &box_max_y_}) box->assign(n, 0);
  cos_phi_.assign(n, 1);
  sin_phi_.assign(n, 0);
  // The bonded pairs' touching test (contact_block): cross(edge, p - start) <= |edge| *
  // depth, depth = kTouchingDepthFraction * sqrt(smaller area), |edge| from the rigid body frame.
  beam_touch_limit_.assign(m, 0);
  for (int b = 0; b < m; ++b) {
    const int i = model_.beam_i[b], j = model_.beam_j[b], k = model_.beam_edge_i[b];
    if (k < 0) continue;
    const Vec2* v = &model_.local_vertices[model_.vertex_begin[i]];
    const Vec2 edge = v[k + 1 == model_.vertex_count(i) ? 0 : k + 1] - v[k];
    beam_touch_limit_[b] = kTouchingDepthFraction * std::sqrt(std::min(model_.area[i], model_.area[j])) * edge.norm();
  }
  // The clipper's first_edge_reach of each bonded pair's first edge, j's edge on the common side
  // (contact_block clips i by j starting there), from j's body frame.
  beam_reach_j_.assign(m, NAN);
  for (int b = 0; b < m; ++b) {
    const int j = model_.beam_j[b], k = model_.beam_edge_j[b];
    if (k >= 0)
      beam_reach_j_[b] = edge_reach(&model_.local_vertices[model_.vertex_begin[j]], model_.vertex_count(j), k);
  }
  // The force pass (force_pass) walks pairs and beams in (i, j) order with i < j.
  for (int b = 0; b < m; ++b)
    if (!(model_.beam_i[b] < model_.beam_j[b]) ||
        (b > 0 && std::make_pair(model_.beam_i[b - 1], model_.beam_j[b - 1]) >=
                      std::make_pair(model_.beam_i[b], model_.beam_j[b])))
      throw std::invalid_argument("model: beam " + std::to_string(b) + " breaks the (i, j) order with i < j");
  force_x_.assign(n, 0);
  force_y_.assign(n, 0);
  torque_.assign(n, 0);
  beam_strain_.assign(m, 0);
  beam_theta_i_.assign(m, 0);
  beam_theta_j_.assign(m, 0);
  beam_ratio_.assign(m, 0);
  beam_broke_.assign(m, 0);
  beam_energy_.assign(m, 0);
  beam_direction0_.resize(m);
  for (int b = 0; b < m; ++b)
    beam_direction0_[b] = Vec2(std::cos(model_.beam_angle[b]), std::sin(model_.beam_angle[b]));
  forces_.assign(m, PairForce{});
  first_partner_.assign(n, 0);  // (reset() builds the incidences, of the beams alone until the first pair list)
  // Verlet margin: a tenth of the mean polygon radius.
  double mean_radius = 0;
  for (double r : model_.bounding_radius) mean_radius += r / std::max(1, n);
  pair_margin_ = 0.1 * mean_radius;
  reset();
}

World::~World() = default;

int World::thread_count() const { return pool_->size(); }

uint64_t state_hash(const State& s) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const void* data, size_t bytes) {
    const unsigned char* c = static_cast<const unsigned char*>(data);
    for (size_t k = 0; k < bytes; ++k) h = (h ^ c[k]) * 1099511628211ull;
  };
  for (const GearArrays* r : {&s.x, &s.y, &s.phi})
    for (const auto& a : *r) mix(a.data(), a.size() * sizeof(double));
  mix(s.beam_intact.data(), s.beam_intact.size());
  mix(&s.time, sizeof s.time);
  mix(&s.step, sizeof s.step);
  return h;
}

void World::reset() {
  const int n = model_.polygon_count;
  state_.dt = def_.dt;
  state_.time = 0;
  state_.step = 0;
  for (int k = 0; k < 6; ++k) {
    state_.x[k].assign(n, 0);
    state_.y[k].assign(n, 0);
    state_.phi[k].assign(n, 0);
  }
  for (int p = 0; p < n; ++p) {
    state_.x[0][p] = model_.initial_position[p].x();
    state_.y[0][p] = model_.initial_position[p].y();
  }
  state_.beam_intact.assign(model_.beam_count, 1);
  intact_beams_ = model_.beam_count;
  pairs_valid_ = false;
  build_incidences();  // every beam intact again
  update_first_partners();
  contact_work_ = broken_energy_ = contact_power_ = 0;
  last_breaks_.clear();
  profile_ = StepProfile{};
}

void World::set_velocity(int k, const Vec2& v, double omega) {
  state_.x[1][k] = v.x() * state_.dt;
  state_.y[1][k] = v.y() * state_.dt;
  state_.phi[1][k] = omega * state_.dt;
}

void World::restore(const State& state, const Counters& counters) {
  state_ = state;
  contact_work_ = counters.contact_work;
  broken_energy_ = counters.broken_energy;
  pairs_valid_ = false;  // the pair list is a cache: any valid list gives the same forces
  last_breaks_.clear();
  build_incidences();  // of the state's intact beams
  update_first_partners();
}

void World::drive_y(const std::vector<int>& polygons, double speed, double ramp_time) {
  DrivenGroup g;
  g.polygons = polygons;
  for (int k : polygons) g.start_y.push_back(state_.y[0][k]);
  g.speed = speed;
  g.ramp_time = ramp_time;
  driven_.push_back(std::move(g));
  apply_driving();
}

double World::driven_force_y(int group) const {
  double f = 0;
  for (int k : driven_[group].polygons) f += force_y_[k];
  return f;
}

// Overwrites the y Gear derivatives of driven polygons with the prescribed motion at state_.time
// (+dt after a step): y = y0 + v t^2/(2 t_r) during the ramp, y0 + v (t - t_r/2) after it.
void World::apply_driving() {
  const double dt = state_.dt;
  for (const DrivenGroup& g : driven_) {
    const double t = state_.time;
    const bool ramping = t < g.ramp_time && g.ramp_time > 0;
    const double a = ramping ? g.speed / g.ramp_time : 0.0;
    const double v = ramping ? a * t : g.speed;
    const double offset = ramping ? 0.5 * a * t * t : g.speed * (t - 0.5 * g.ramp_time);
    for (size_t q = 0; q < g.polygons.size(); ++q) {
      const int k = g.polygons[q];
      state_.y[0][k] = g.start_y[q] + offset;
      state_.y[1][k] = v * dt;
      state_.y[2][k] = 0.5 * a * dt * dt;
      state_.y[3][k] = state_.y[4][k] = state_.y[5][k] = 0;
    }
  }
}

void World::set_plate(const Plate& plate) {
  plate_ = plate;
  plate_->normal.normalize();
}

void World::set_physics(const PhysicsDef& def) {
  // Rescale the Gear derivatives when the step changes: r_k ~ dt^k.
  if (def.dt != state_.dt && state_.dt > 0) {
    const double ratio = def.dt / state_.dt;
    double f = 1;
    for (int k = 1; k < 6; ++k) {
      f *= ratio;
      for (auto* r : {&state_.x, &state_.y, &state_.phi})
        for (double& v : (*r)[k]) v *= f;
    }
    state_.dt = def.dt;
  }
  // The sums add every slot they list: a switched-off force's slots must hold zeros (x + 0 == x
  // but for x = -0, and a sum that starts at +0 never reaches -0).
  if (def_.contacts_enabled && !def.contacts_enabled)
    std::fill(forces_.begin(), forces_.begin() + beam_slot0_, PairForce{});
  if (def_.beams_enabled && !def.beams_enabled) std::fill(forces_.begin() + beam_slot0_, forces_.end(), PairForce{});
  def_ = def;
}

void World::initialize() {
  // Starting the Gear scheme with r3 = r4 = r5 = 0 costs an energy error of order dt^2 in the
  // first steps (3.5e-4 relative for random velocities at dt = 1e-6 s). Instead the higher
  // derivatives come from the time derivatives of the acceleration along the Taylor trajectory
  // x(tau) = x + v tau + a tau^2/2 + j tau^3/6, by central differences at tau = +-h, +-2h, h = dt.
  const bool breaking = def_.breaking_enabled;
  def_.breaking_enabled = false;  // no breaking from these evaluations
  const int n = model_.polygon_count;
  const double dt = state_.dt, h = dt;
  GearArrays* coordinates[3] = {&state_.x, &state_.y, &state_.phi};
  const std::vector<double>* inertia[3] = {&model_.mass, &model_.mass, &model_.inertia};
  std::vector<double>* force[3] = {&force_x_, &force_y_, &torque_};
  // Time derivatives (unscaled) of each coordinate: [coordinate][order 0..5][polygon].
  std::array<std::array<std::vector<double>, 6>, 3> d;
  for (int c = 0; c < 3; ++c) {
    d[c][0] = (*coordinates[c])[0];
    d[c][1] = (*coordinates[c])[1];
    for (double& v : d[c][1]) v /= dt;
    for (int k = 2; k < 6; ++k) d[c][k].assign(n, 0.0);
  }
  const GearArrays saved[3] = {state_.x, state_.y, state_.phi};
  // Acceleration of every coordinate at the trajectory time tau (velocity set too, for damping).
  auto acceleration_at = [&](double tau, std::array<std::vector<double>, 3>* out) {
    for (int c = 0; c < 3; ++c) {
      GearArrays& r = *coordinates[c];
      for (int p = 0; p < n; ++p) {
        const double v = d[c][1][p], a = d[c][2][p], j = d[c][3][p];
        r[0][p] = d[c][0][p] + tau * (v + tau * (a / 2 + tau * j / 6));
        r[1][p] = dt * (v + tau * (a + tau * j / 2));
      }
    }
    evaluate_forces();
    for (int c = 0; c < 3; ++c) {
      (*out)[c].resize(n);
      for (int p = 0; p < n; ++p) (*out)[c][p] = (*force[c])[p] / (*inertia[c])[p];
    }
  };
  std::array<std::vector<double>, 3> a0, plus1, minus1, plus2, minus2;
  acceleration_at(0, &a0);
  for (int c = 0; c < 3; ++c) d[c][2] = a0[c];
  for (int pass = 0; pass < 2; ++pass) {  // the second pass includes the jerk in the trajectory
    acceleration_at(h, &plus1);
    acceleration_at(-h, &minus1);
    acceleration_at(2 * h, &plus2);
    acceleration_at(-2 * h, &minus2);
    for (int c = 0; c < 3; ++c)
      for (int p = 0; p < n; ++p) {
        d[c][3][p] = (plus1[c][p] - minus1[c][p]) / (2 * h);
        d[c][4][p] = (plus1[c][p] - 2 * a0[c][p] + minus1[c][p]) / (h * h);
        d[c][5][p] = (plus2[c][p] - 2 * plus1[c][p] + 2 * minus1[c][p] - minus2[c][p]) / (2 * h * h * h);
      }
  }
  state_.x = saved[0];
  state_.y = saved[1];
  state_.phi = saved[2];
  for (int c = 0; c < 3; ++c) {
    GearArrays& r = *coordinates[c];
    double f = 1;
    for (int k = 1; k < 6; ++k) {
      f *= dt / static_cast<double>(k);  // r_k = dt^k/k! d^k r/dt^k
      if (k >= 2)
        for (int p = 0; p < n; ++p) r[k][p] = f * d[c][k][p];
    }
  }
  // Leave the force arrays and diagnostics as at tau = 0.
  evaluate_forces();
  def_.breaking_enabled = breaking;
  contact_work_ = 0;
  last_breaks_.clear();
  profile_ = StepProfile{};
}

void World::world_vertices(int k, Vec2* out) const {
  const double c = std::cos(state_.phi[0][k]), s = std::sin(state_.phi[0][k]);
  const Vec2 centre = position(k);
  for (int v = model_.vertex_begin[k]; v < model_.vertex_begin[k + 1]; ++v)
    *out++ = centre + rotate(model_.local_vertices[v], c, s);
}

// ---------------------------------------------------------------- step phases

template <typename Body>
void World::parallel(int64_t n, Body body) {
  pool_->parallel_for(n, grain_, [&body](int64_t begin, int64_t end) {
    for (int64_t k = begin; k < end; ++k) body(static_cast<int>(k));
  });
}

void World::step() {
  auto t0 = Clock::now();
  predict();
  profile_.predict += seconds_since(t0);
  last_breaks_.clear();
  evaluate_forces();
  t0 = Clock::now();
  correct();
  state_.time += state_.dt;
  state_.step += 1;
  if (!driven_.empty()) apply_driving();
  profile_.correct += seconds_since(t0);
}

void World::predict() {
  // Element-wise: each polygon's derivatives only.
  GearArrays* coordinates[3] = {&state_.x, &state_.y, &state_.phi};
  for (GearArrays* r : coordinates) {
    pool_->parallel_for(model_.polygon_count, grain_, [r](int64_t begin, int64_t end) {
      if (!gear_predict_lanes(*r, begin, end)) gear_predict(*r, begin, end);
    });
  }
}

void World::evaluate_forces() {
  contact_count_ = 0;
  contact_power_ = 0;
  if (def_.contacts_enabled) {
    const auto t0 = Clock::now();
    update_pairs();  // from the predicted positions; the geometry is made in the force pass
    profile_.broad_phase += seconds_since(t0);
  } else if (def_.beams_enabled) {
    // The beams need each polygon's cos and sin of phi, otherwise kept by geometry_range.
    const auto t0 = Clock::now();
    parallel(model_.polygon_count, [this](int k) {
      cos_phi_[k] = std::cos(state_.phi[0][k]);
      sin_phi_[k] = std::sin(state_.phi[0][k]);
    });
    profile_.beams += seconds_since(t0);
  }
  if (incidences_stale_) {  // beam_intact may have changed through mutable_state()
    build_incidences();
    update_first_partners();
  }
  force_pass();
  if (plate_) {
    const auto t0 = Clock::now();
    const PlatePass plate = add_plate_forces(model_, state_, def_, *plate_, &plate_candidates_, force_x_.data(),
                                             force_y_.data(), torque_.data());
    plate_contacts_ = plate.contacts;
    contact_count_ += plate.contacts;
    contact_power_ += plate.power;
    profile_.contacts += seconds_since(t0);
  }
}

// Polygons [begin, end): reads predicted x, y, phi; writes cos and sin of phi, the world-frame
// vertices and the bounding boxes.
void World::geometry_range(int64_t begin, int64_t end) {
  GeometryArrays g;
  g.x = state_.x[0].data(), g.y = state_.y[0].data(), g.phi = state_.phi[0].data();
  g.vertex_begin = model_.vertex_begin.data(), g.local = model_.local_vertices.data(), g.world = vertices_.data();
  g.cos_phi = cos_phi_.data(), g.sin_phi = sin_phi_.data();
  g.box_min_x = box_min_x_.data(), g.box_max_x = box_max_x_.data();
  g.box_min_y = box_min_y_.data(), g.box_max_y = box_max_y_.data();
  if (!geometry_lanes(g, begin, end)) geometry_scalar(g, begin, end);
}

// Reads centroids; rebuilds the Verlet pair list, its beam lookup and its CSR when needed.
void World::update_pairs() {
  const int n = model_.polygon_count;
  if (pairs_valid_) {
    // Rebuild when two polygons may have closed the margin: the sum of the two largest
    // displacements since the last build exceeds 2 * margin.
    double first = 0, second = 0;
    for (int k = 0; k < n; ++k) {
      const double dx = state_.x[0][k] - pair_reference_x_[k], dy = state_.y[0][k] - pair_reference_y_[k];
      const double d2 = dx * dx + dy * dy;
      if (d2 > second) {
        if (d2 > first)
          second = first, first = d2;
        else
          second = d2;
      }
    }
    if (std::sqrt(first) + std::sqrt(second) <= 2 * pair_margin_) return;
  }
  ++profile_.broad_phase_rebuilds;
  pairs_valid_ = true;
  pair_reference_x_ = state_.x[0];
  pair_reference_y_ = state_.y[0];
  broad_phase_.find_pairs(state_.x[0].data(), state_.y[0].data(), model_.bounding_radius.data(), n, pair_margin_,
                          &pairs_);
  const size_t m = pairs_.size();
  // Beams are sorted by (i, j) like the pairs: merge to find each pair's beam.
  pair_beam_.assign(m, -1);
  for (size_t p = 0, b = 0; p < m && b < static_cast<size_t>(model_.beam_count);) {
    const int bi = model_.beam_i[b], bj = model_.beam_j[b];
    if (pairs_[p].i == bi && pairs_[p].j == bj)
      pair_beam_[p++] = static_cast<int>(b++);
    else if (pairs_[p].i < bi || (pairs_[p].i == bi && pairs_[p].j < bj))
      ++p;
    else
      ++b;
  }
  // Every slot zero until evaluated (the beams' too: with the beams off they stay zero).
  forces_.assign(m + static_cast<size_t>(model_.beam_count), PairForce{});
  beam_slot0_ = static_cast<int>(m);
  build_incidences();
  contact_active_.resize(m);
  contact_power_pair_.resize(m);
  // The bonded neighbours with their common side's edges (the touching test and the clipper's
  // first edge), and the other pairs.
  pair_hint_i_.assign(m, -1);
  pair_hint_j_.assign(m, -1);
  hinted_pairs_.clear();
  plain_pairs_.clear();
  for (size_t p = 0; p < m; ++p) {
    const int beam = pair_beam_[p];
    const auto fits = [](int edge) { return edge >= 0 && edge <= INT8_MAX; };
    if (beam >= 0 && fits(model_.beam_edge_i[beam]) && fits(model_.beam_edge_j[beam])) {
      pair_hint_i_[p] = static_cast<int8_t>(model_.beam_edge_i[beam]);
      pair_hint_j_[p] = static_cast<int8_t>(model_.beam_edge_j[beam]);
      hinted_pairs_.push_back(static_cast<int>(p));
    } else {
      plain_pairs_.push_back(static_cast<int>(p));
    }
  }
  contact_candidates_.resize(m);
  pair_reach_ = 0;
  for (const CandidatePair& pair : pairs_) pair_reach_ = std::max(pair_reach_, pair.j - pair.i);
  update_first_partners();
}

// ---------------------------------------------------------------- the force pass
//
// Geometry, contacts, beams and the per-polygon sums run as one pass over blocks of polygons in
// id order (World::set_force_block, 256 by default): the geometry (vertices, boxes, cos and sin)
// of the polygons the block's pairs reach (up to pair_reach_ ids past the block, made once, just
// ahead of use), the contacts of the pairs whose first polygon i lies in the block, then its
// beams (i in the block), then the sums of the polygons whose every pair and beam has been
// evaluated. A range's pairs also reach the first pair_reach_ polygons of the next range, whose
// geometry is therefore made before the pass (each range's first pair_reach_ polygons, by that
// range), and a range makes its own geometry from there on: no range reads geometry that another
// range makes during the pass. Pairs and beams are sorted by (i, j) with i < j, so polygon k is
// complete once the block holding k is done, provided the pairs and beams with i < k that touch
// it were evaluated by the same thread: every pair and beam of k has i >= first_partner_[k]
// (its first incidence's i). The few polygons near the start of a thread's range whose first
// partner lies in an earlier range (the first rows of every range but the first) are summed
// after the pass. Each slot is written by one task and each polygon is summed in the same fixed
// order wherever it is summed, so the forces do not depend on the thread count or the block
// size; what the blocks change is that a block's vertices, slots and polygon data are still in
// the cache when the next stage reads them (the separate whole-solid loops this replaced
// streamed them from memory four times).

// Clips the sifted pairs candidates[0, count) and writes their results; returns how many overlap.
// bonded: they are bonded neighbours (hinted pairs); under the paper's contact law their overlaps
// are then clipped eight at a time where the CPU allows (clip_lanes.h: the same results bit for
// bit), the pairs the lanes do not take one by one.
int World::clip_candidates(const int* candidates, int count, bool bonded, int* lanes) {
  const bool damping = def_.damping_enabled && def_.contact_damping_ratio > 0;
  const double inv_dt = 1.0 / state_.dt;
  int active = 0;
  auto record = [&](int p, const Contact& contact) {
    const int i = pairs_[p].i, j = pairs_[p].j;
    const Vec2 ci = position(i), cj = position(j);
    ++active;
    const Vec2 arm_i = contact.point - ci, arm_j = contact.point - cj;
    // Relative normal velocity of the contact point (j relative to i), predicted velocities.
    const Vec2 v_i = Vec2(state_.x[1][i], state_.y[1][i]) * inv_dt + state_.phi[1][i] * inv_dt * perp(arm_i);
    const Vec2 v_j = Vec2(state_.x[1][j], state_.y[1][j]) * inv_dt + state_.phi[1][j] * inv_dt * perp(arm_j);
    const double approach = (v_j - v_i).dot(contact.normal);  // > 0 when separating
    double f = contact.force;
    if (damping) {
      const double reduced_mass = model_.mass[i] * model_.mass[j] / (model_.mass[i] + model_.mass[j]);
      f -= 2.0 * def_.contact_damping_ratio * std::sqrt(contact.stiffness * reduced_mass) * approach;
      f = std::max(f, 0.0);  // damping never makes the contact attractive
    }
    const Vec2 force_j = f * contact.normal;
    forces_[p] = {force_j.x(), force_j.y(), {cross(arm_j, force_j), -cross(arm_i, force_j)}};
    contact_active_[p] = 1;
    contact_power_pair_[p] = f * approach;
  };
  auto clip_one = [&](int p) {
    const int i = pairs_[p].i, j = pairs_[p].j;
    const int vi = model_.vertex_begin[i], vj = model_.vertex_begin[j];
    const int ni = model_.vertex_count(i), nj = model_.vertex_count(j);
    const int beam = pair_beam_[p];
    Contact contact;
    if (compute_contact(&vertices_[vi], ni, position(i), model_.equal_area_diameter[i], &vertices_[vj], nj, position(j),
                        model_.equal_area_diameter[j], std::min(model_.area[i], model_.area[j]), model_.Y, &contact,
                        pair_hint_j_[p], def_.contact_law, beam >= 0 ? model_.beam_section[beam] : 0.0,
                        pair_hint_j_[p] >= 0 ? beam_reach_j_[beam] : NAN))
      record(p, contact);
  };
  int c = 0;
  if (bonded && def_.contact_law == ContactLaw::kPaper && lanes_enabled()) {
    OverlapBatch batch;
    ConvexOverlap overlaps[kOverlapLanes];
    bool overlapping[kOverlapLanes];
    for (; c < count; c += batch.used) {
      batch.used = std::min(kOverlapLanes, count - c);
      for (int lane = 0; lane < batch.used; ++lane) {
        const int p = candidates[c + lane];
        const int i = pairs_[p].i, j = pairs_[p].j;
        batch.a_begin[lane] = model_.vertex_begin[i];
        batch.na[lane] = model_.vertex_count(i);
        batch.b_begin[lane] = model_.vertex_begin[j];
        batch.nb[lane] = model_.vertex_count(j);
        batch.first_edge[lane] = pair_hint_j_[p];
        batch.first_edge_reach[lane] = beam_reach_j_[pair_beam_[p]];
        batch.area_tolerance[lane] = kTouchingAreaFraction * std::min(model_.area[i], model_.area[j]);
      }
      const unsigned done = convex_overlap_lanes(vertices_.data(), batch, overlaps, overlapping);
      *lanes += __builtin_popcount(done);
      for (int lane = 0; lane < batch.used; ++lane) {
        const int p = candidates[c + lane];
        if (!(done >> lane & 1)) {
          clip_one(p);
          continue;
        }
        if (!overlapping[lane]) continue;
        const int i = pairs_[p].i, j = pairs_[p].j;
        Contact contact;
        contact_from_overlap(overlaps[lane], position(i), model_.equal_area_diameter[i], position(j),
                             model_.equal_area_diameter[j], model_.Y, &contact, ContactLaw::kPaper,
                             model_.beam_section[pair_beam_[p]]);
        record(p, contact);
      }
    }
  }
  for (; c < count; ++c) clip_one(candidates[c]);
  return active;
}

// Reads vertices, boxes and pairs; writes the force, activity and power of the bonded
// neighbours from hinted_pairs_[*h] and the other pairs from plain_pairs_[*q] whose first
// polygon i is below z, and moves *h and *q past them; returns how many overlap.
//
// The pairs are first sifted without branches (whether two boxes overlap or a bonded neighbour
// reaches past the common side is data-dependent and mispredicts often) into a list of the
// pairs that may overlap, which are then clipped. Bonded neighbours (the pairs with a common
// side) and the others are sifted in separate loops, so the kind of test is not a branch either.
int World::contact_block(size_t* h, size_t* q, int z, int* lanes) {
  auto boxes_overlap = [this](int i, int j) {
    return !((box_min_x_[i] > box_max_x_[j]) | (box_min_x_[j] > box_max_x_[i]) | (box_min_y_[i] > box_max_y_[j]) |
             (box_min_y_[j] > box_max_y_[i]));
  };
  auto clear = [this](int p) {
    contact_active_[p] = 0;
    contact_power_pair_[p] = 0;
    forces_[p] = PairForce{};
  };
  // Bonded neighbours: no overlap when all of j's vertices lie outside i's edge on their common
  // side, up to the clipper's touching tolerance (see compute_contact).
  // (The block's end is found in the same loops: pairs_[p].i is read there anyway.)
  int* candidates = contact_candidates_.data() + *h;  // (*h may be size(): no element taken)
  int count = 0;
  for (; *h < hinted_pairs_.size(); ++*h) {
    const int p = hinted_pairs_[*h];
    const int i = pairs_[p].i, j = pairs_[p].j;
    if (i >= z) break;
    clear(p);
    const int vi = model_.vertex_begin[i], vj = model_.vertex_begin[j], ni = model_.vertex_count(i);
    const int k = pair_hint_i_[p];
    const Vec2 e0 = vertices_[vi + k];
    const Vec2 d = vertices_[vi + (k + 1 == ni ? 0 : k + 1)] - e0;
    double deepest = -INFINITY;
    for (int v = vj; v < model_.vertex_begin[j + 1]; ++v) deepest = std::max(deepest, cross(d, vertices_[v] - e0));
    candidates[count] = p;
    count += boxes_overlap(i, j) & (deepest > beam_touch_limit_[pair_beam_[p]]);
  }
  int active = clip_candidates(candidates, count, true, lanes);
  candidates = contact_candidates_.data() + hinted_pairs_.size() + *q;
  count = 0;
  for (; *q < plain_pairs_.size(); ++*q) {
    const int p = plain_pairs_[*q];
    const int i = pairs_[p].i;
    if (i >= z) break;
    clear(p);
    candidates[count] = p;
    count += boxes_overlap(i, pairs_[p].j);
  }
  return active + clip_candidates(candidates, count, false, lanes);
}

// Reads predicted x, y, phi and beam_intact; writes the force, strain, angles and breaking ratio
// of the beams from *next whose first polygon i is below z, moving *next past them, and breaks
// beams (the events are collected in beam order by collect_breaks). Counts the intact and the
// broken beams into *intact and *broke, and those the lanes took into *lanes. Without damping,
// eight beams at a time go to the vector lanes (beam_lanes.h), which leave the beams that may
// break, and the rare others, to the scalar code here; the results are the same bit for bit.
void World::beam_block(int* next, int z, int* intact, int* broke, int* lanes) {
  const bool damping = def_.damping_enabled && def_.beam_damping_ratio > 0;
  const double inv_dt = 1.0 / state_.dt;
  PairForce* beam_force = forces_.data() + beam_slot0_;
  auto evaluate = [&](int b) {
    beam_broke_[b] = 0;
    if (!state_.beam_intact[b]) {
      beam_force[b] = PairForce{};
      return;
    }
    const int i = model_.beam_i[b], j = model_.beam_j[b];
    const Vec2 d(state_.x[0][j] - state_.x[0][i], state_.y[0][j] - state_.y[0][i]);
    const BeamEvaluation e = evaluate_beam(model_.beam[b], model_.beam_length[b], beam_direction0_[b], d,
                                           state_.phi[0][i], state_.phi[0][j], cos_phi_[i], sin_phi_[i]);
    const double ratio = counted_ratio(breaking_ratio(e.strain, e.theta_i, e.theta_j, def_.t_eps, def_.t_theta),
                                       e.strain, def_.break_mode);
    beam_strain_[b] = e.strain;
    beam_theta_i_[b] = e.theta_i;
    beam_theta_j_[b] = e.theta_j;
    beam_ratio_[b] = ratio;
    beam_energy_[b] = e.energy;
    if (def_.breaking_enabled && breaks(ratio, e.strain, def_.break_mode)) {
      // Removed for good; its elastic energy counts as dissipated (docs/model.md#breaking).
      state_.beam_intact[b] = 0;
      beam_broke_[b] = 1;
      beam_force[b] = PairForce{};
      ++*broke;
      return;
    }
    ++*intact;
    Vec2 force_j = e.force_j;
    if (damping) {
      const Vec2 unit = d.normalized();
      const Vec2 dv(state_.x[1][j] - state_.x[1][i], state_.y[1][j] - state_.y[1][i]);
      const double rate = dv.dot(unit) * inv_dt;  // dl/dt, cm/s
      const double reduced_mass = model_.mass[i] * model_.mass[j] / (model_.mass[i] + model_.mass[j]);
      force_j -= 2.0 * def_.beam_damping_ratio * std::sqrt(model_.beam[b].alpha * reduced_mass) * rate * unit;
    }
    beam_force[b] = {force_j.x(), force_j.y(), {e.torque_j, e.torque_i}};
  };
  if (!damping && lanes_enabled()) {
    static_assert(sizeof(PairForce) == 4 * sizeof(double), "PairForce: fx, fy, torque on j, torque on i");
    BeamArrays a;
    a.x = state_.x[0].data(), a.y = state_.y[0].data(), a.phi = state_.phi[0].data();
    a.cos_phi = cos_phi_.data(), a.sin_phi = sin_phi_.data();
    a.beam_i = model_.beam_i.data(), a.beam_j = model_.beam_j.data();
    a.constants = model_.beam.data(), a.length = model_.beam_length.data(), a.direction0 = beam_direction0_.data();
    a.intact = state_.beam_intact.data();
    a.t_eps = def_.t_eps, a.t_theta = def_.t_theta, a.stretch_mode = def_.break_mode == BreakMode::kStretch;
    a.strain = beam_strain_.data(), a.theta_i = beam_theta_i_.data(), a.theta_j = beam_theta_j_.data();
    a.ratio = beam_ratio_.data(), a.energy = beam_energy_.data(), a.force = reinterpret_cast<double*>(beam_force);
    // Beams are sorted by i: the block's are those before the first with i >= z.
    const int end = static_cast<int>(std::lower_bound(model_.beam_i.begin() + *next, model_.beam_i.end(), z) -
                                     model_.beam_i.begin());
    uint8_t done[64];  // per batch, the lanes the kernel did
    for (int batches; (batches = std::min<int>(64, (end - *next) / kLanes)) > 0;) {
      const int64_t count = evaluate_beams_lanes(a, *next, batches, done);
      if (count < 0) break;  // lanes off
      std::memset(&beam_broke_[*next], 0, static_cast<size_t>(batches) * kLanes);
      *intact += static_cast<int>(count);
      *lanes += static_cast<int>(count);
      for (int n = 0; n < batches; ++n, *next += kLanes)
        if (done[n] != 0xff)
          for (int lane = 0; lane < kLanes; ++lane)
            if (!(done[n] >> lane & 1)) evaluate(*next + lane);
    }
  }
  for (; *next < model_.beam_count && model_.beam_i[*next] < z; ++*next) evaluate(*next);
}

// Polygon k's force and torque: its contacts (in pair order), then its beams (in beam order).
// A fixed order, so the sums are bit-identical for any number of threads.
void World::sum_polygon(int k) {
  double fx = 0, fy = 0, torque = 0;
  // One loop over both (one data-dependent loop exit, not two) and without branches: which end
  // is k is data-dependent and mispredicts often, so the force's sign is flipped by its sign bit
  // (x + (-f) == x - f exactly); inactive contacts and broken beams hold zero forces.
  for (int e = incidence_start_[k]; e < incidence_end_[k]; ++e) {
    const Incidence in = incidence_[e];
    const PairForce& f = forces_[in.slot];
    const uint64_t flip = static_cast<uint64_t>(in.is_i) << 63;
    fx += flip_sign(f.fx, flip);
    fy += flip_sign(f.fy, flip);
    torque += f.torque[in.is_i];
  }
  force_x_[k] = fx;
  force_y_[k] = fy;
  torque_[k] = torque;
}

// The incidence CSR over the current pairs (slots [0, beam_slot0_)) and the intact beams (slot
// beam_slot0_ + b): all contacts are entered before any beam, each list in ascending order.
// A broken beam's slot holds zeros, which add nothing to a sum that starts at +0 (x + (-0) == x
// always, x + (+0) == x but for x = -0, and such a sum is never -0), so it is left out: here,
// and when it breaks (drop_beam_incidences).
void World::build_incidences() {
  incidences_stale_ = false;
  const int n = model_.polygon_count, beams = model_.beam_count;
  const size_t m = static_cast<size_t>(beam_slot0_);
  auto intact = [this](int b) { return state_.beam_intact[b] != 0; };
  incidence_start_.assign(n + 1, 0);
  for (size_t p = 0; p < m; ++p) ++incidence_start_[pairs_[p].i + 1], ++incidence_start_[pairs_[p].j + 1];
  for (int b = 0; b < beams; ++b)
    if (intact(b)) ++incidence_start_[model_.beam_i[b] + 1], ++incidence_start_[model_.beam_j[b] + 1];
  for (int k = 0; k < n; ++k) incidence_start_[k + 1] += incidence_start_[k];
  incidence_.resize(incidence_start_[n]);
  std::vector<int> cursor(incidence_start_.begin(), incidence_start_.end() - 1);
  for (size_t p = 0; p < m; ++p) {
    incidence_[cursor[pairs_[p].i]++] = {static_cast<int>(p), 1};
    incidence_[cursor[pairs_[p].j]++] = {static_cast<int>(p), 0};
  }
  for (int b = 0; b < beams; ++b) {
    if (!intact(b)) continue;
    incidence_[cursor[model_.beam_i[b]]++] = {beam_slot0_ + b, 1};
    incidence_[cursor[model_.beam_j[b]]++] = {beam_slot0_ + b, 0};
  }
  incidence_end_.assign(incidence_start_.begin() + 1, incidence_start_.end());
}

// Beam b broke: its two incidences leave their polygons' lists (the others keep their order).
void World::drop_beam_incidences(int b) {
  for (const int k : {model_.beam_i[b], model_.beam_j[b]}) {
    Incidence* const first = incidence_.data() + incidence_start_[k];
    Incidence* const last = incidence_.data() + incidence_end_[k];
    Incidence* const gone =
        std::find_if(first, last, [slot = beam_slot0_ + b](const Incidence& in) { return in.slot == slot; });
    if (gone == last) continue;  // not listed (already dropped)
    std::copy(gone + 1, last, gone);
    --incidence_end_[k];
  }
}

// Each polygon's smallest first polygon (i) over its pairs and beams (itself if it has none).
// Beams that break later leave only larger or equal values, and a first partner below the true
// one only sends the polygon to the late sums: this changes when the incidences are rebuilt.
void World::update_first_partners() {
  parallel(model_.polygon_count, [&](int k) {
    int first = k;
    for (int e = incidence_start_[k]; e < incidence_end_[k]; ++e) {
      const int slot = incidence_[e].slot;
      first = std::min(first, slot < beam_slot0_ ? pairs_[slot].i : model_.beam_i[slot - beam_slot0_]);
    }
    first_partner_[k] = first;
  });
}

// One thread's range [begin, end) of the pass, block by block; `stage` (the calling thread's,
// which runs the first range; null for the others) gathers its seconds in contacts, beams, sums
// and geometry.
World::RangeCounts World::force_range(int64_t begin, int64_t end, double* stage) {
  const bool contacts = def_.contacts_enabled, beams = def_.beams_enabled;
  const int64_t reach = pair_reach_;
  int64_t frontier = begin > 0 ? std::min(end, begin + reach) : begin;  // geometry done before the pass
  // The range's first pair (of each list) and beam: the first whose i is >= begin.
  auto first_i_at_least = [&](const std::vector<int>& list) {
    return static_cast<size_t>(
        std::partition_point(list.begin(), list.end(), [&](int p) { return pairs_[p].i < begin; }) - list.begin());
  };
  size_t h = contacts ? first_i_at_least(hinted_pairs_) : 0, q = contacts ? first_i_at_least(plain_pairs_) : 0;
  int b = static_cast<int>(std::lower_bound(model_.beam_i.begin(), model_.beam_i.end(), static_cast<int>(begin)) -
                           model_.beam_i.begin());
  RangeCounts counts;
  std::vector<int> late;  // this range's polygons with pairs in an earlier range
  for (int64_t a = begin; a < end; a += force_block_) {
    const int z = static_cast<int>(std::min(end, a + force_block_));
    Clock::time_point tg, t0, t1, t2;
    if (stage) tg = Clock::now();
    if (contacts && frontier < std::min(end, z + reach)) {
      geometry_range(frontier, std::min(end, z + reach));
      frontier = std::min(end, z + reach);
    }
    if (stage) t0 = Clock::now();
    if (contacts) counts.active += contact_block(&h, &q, z, &counts.lanes);
    if (stage) t1 = Clock::now();
    if (beams) beam_block(&b, z, &counts.intact, &counts.broke, &counts.lane_beams);
    if (stage) t2 = Clock::now();
    for (int k = static_cast<int>(a); k < z; ++k) {
      if (first_partner_[k] >= begin)
        sum_polygon(k);
      else
        late.push_back(k);
    }
    if (stage) {
      const auto t3 = Clock::now();
      stage[0] += std::chrono::duration<double>(t1 - t0).count();
      stage[1] += std::chrono::duration<double>(t2 - t1).count();
      stage[2] += std::chrono::duration<double>(t3 - t2).count();
      stage[3] += std::chrono::duration<double>(t0 - tg).count();
    }
  }
  if (!late.empty()) {
    const std::lock_guard<std::mutex> lock(late_mutex_);
    late_polygons_.insert(late_polygons_.end(), late.begin(), late.end());
  }
  return counts;
}

void World::force_pass() {
  const bool contacts = def_.contacts_enabled, beams = def_.beams_enabled;
  const int n = model_.polygon_count;
  std::atomic<int> active_count{0}, intact_count{0}, break_count{0}, lane_count{0}, lane_beam_count{0};
  double stage[4] = {0, 0, 0, 0};  // the calling thread's seconds in contacts, beams, sums, geometry
  if (contacts) {
    // Each range's first `reach` polygons: the earlier range's last pairs reach them.
    const auto t0 = Clock::now();
    pool_->parallel_for(n, grain_, [&](int64_t begin, int64_t end) {
      if (begin > 0) geometry_range(begin, std::min(end, begin + pair_reach_));
    });
    profile_.geometry += seconds_since(t0);
  }
  const auto pass_start = Clock::now();
  pool_->parallel_for(n, grain_, [&](int64_t begin, int64_t end) {
    const RangeCounts c = force_range(begin, end, begin == 0 ? stage : nullptr);  // the calling thread runs range 0
    active_count += c.active;
    intact_count += c.intact;
    break_count += c.broke;
    lane_count += c.lanes;
    lane_beam_count += c.lane_beams;
  });
  // The polygons whose pairs began in an earlier range (none on one thread). Their order in the
  // list depends on the threads' timing, but each is summed alone, in its fixed order.
  const auto late_start = Clock::now();
  for (int k : late_polygons_) sum_polygon(k);
  late_polygons_.clear();
  const double late = seconds_since(late_start);
  // The pass's wall time, shared out as the calling thread spent it.
  const double pass = std::chrono::duration<double>(late_start - pass_start).count();
  const double measured = (contacts ? stage[0] : 0) + stage[1] + stage[2] + stage[3];
  const double scale = measured > 0 ? pass / measured : 0;
  if (contacts) profile_.contacts += stage[0] * scale;
  profile_.beams += stage[1] * scale;
  profile_.accumulate += stage[2] * scale + late;
  profile_.geometry += stage[3] * scale;
  contact_count_ = active_count;
  lane_pair_count_ = lane_count;
  lane_beam_count_ = lane_beam_count;
  if (beams) intact_beams_ = intact_count;
  if (contacts) {
    // Power summed in pair order: the same for any thread count.
    const auto t0 = Clock::now();
    double power = 0;
    for (size_t p = 0; p < pairs_.size(); ++p) power += contact_power_pair_[p];
    contact_power_ = power;
    profile_.contacts += seconds_since(t0);
  }
  if (break_count > 0) {
    const auto t0 = Clock::now();
    collect_breaks();
    profile_.beams += seconds_since(t0);
  }
}

// The breaks of this evaluation, in beam order.
void World::collect_breaks() {
  for (int b = 0; b < model_.beam_count; ++b) {
    if (!beam_broke_[b]) continue;
    drop_beam_incidences(b);
    broken_energy_ += beam_energy_[b];
    const int i = model_.beam_i[b], j = model_.beam_j[b];
    const double s = beam_strain_[b] / def_.t_eps;
    last_breaks_.push_back({state_.step + 1, state_.time + state_.dt, b, beam_strain_[b], beam_theta_i_[b],
                            beam_theta_j_[b], s * s,
                            std::max(std::abs(beam_theta_i_[b]), std::abs(beam_theta_j_[b])) / def_.t_theta,
                            0.5 * (position(i) + position(j))});
  }
}

void World::correct() {
  const bool velocity_dependent =
      def_.damping_enabled && (def_.contact_damping_ratio > 0 || def_.beam_damping_ratio > 0);
  const double c0 = velocity_dependent ? kGearCorrectorVelocityDependent0 : kGearCorrector[0];
  const double half_dt2 = 0.5 * state_.dt * state_.dt;
  struct Part {
    GearArrays* r;
    const double* force;
    const double* inertia;
  };
  const Part parts[3] = {{&state_.x, force_x_.data(), model_.mass.data()},
                         {&state_.y, force_y_.data(), model_.mass.data()},
                         {&state_.phi, torque_.data(), model_.inertia.data()}};
  for (const Part& part : parts)
    pool_->parallel_for(model_.polygon_count, grain_, [&](int64_t begin, int64_t end) {
      if (!gear_correct_lanes(*part.r, part.force, part.inertia, half_dt2, c0, begin, end))
        gear_correct(*part.r, part.force, part.inertia, half_dt2, c0, begin, end);
    });
  // Work against the overlap forces, from their power at the predicted state.
  contact_work_ -= contact_power_ * state_.dt;
}

// ---------------------------------------------------------------- diagnostics

Energies World::energies() const {
  Energies e;
  const double inv_dt = 1.0 / state_.dt;
  for (int k = 0; k < model_.polygon_count; ++k) {
    const double vx = state_.x[1][k] * inv_dt, vy = state_.y[1][k] * inv_dt, w = state_.phi[1][k] * inv_dt;
    e.translational += 0.5 * model_.mass[k] * (vx * vx + vy * vy);
    e.rotational += 0.5 * model_.inertia[k] * w * w;
  }
  if (def_.beams_enabled) {
    // cos and sin of each polygon's angle once (a beam needs those of its end i).
    std::vector<double> cos_phi(model_.polygon_count), sin_phi(model_.polygon_count);
    for (int k = 0; k < model_.polygon_count; ++k)
      cos_phi[k] = std::cos(state_.phi[0][k]), sin_phi[k] = std::sin(state_.phi[0][k]);
    for (int b = 0; b < model_.beam_count; ++b) {
      if (!state_.beam_intact[b]) continue;
      const int i = model_.beam_i[b], j = model_.beam_j[b];
      e.beam += evaluate_beam(model_.beam[b], model_.beam_length[b], beam_direction0_[b], position(j) - position(i),
                              state_.phi[0][i], state_.phi[0][j], cos_phi[i], sin_phi[i])
                    .energy;
    }
  }
  e.contact_work = contact_work_;
  e.broken = broken_energy_;
  return e;
}

double World::contact_energy() const {
  if (def_.contact_law != ContactLaw::kPotential) return NAN;
  double energy = 0;
  if (plate_) {
    std::vector<int> candidates;
    std::vector<double> fx(model_.polygon_count), fy(model_.polygon_count), torque(model_.polygon_count);
    energy += add_plate_forces(model_, state_, def_, *plate_, &candidates, fx.data(), fy.data(), torque.data()).energy;
  }
  if (!def_.contacts_enabled) return energy;
  Vec2 a[kMaxPolygonVertices], b[kMaxPolygonVertices];
  for (size_t p = 0; p < pairs_.size(); ++p) {  // the Verlet list holds every pair within its margin
    const int i = pairs_[p].i, j = pairs_[p].j, beam = pair_beam_[p];
    world_vertices(i, a);
    world_vertices(j, b);
    Contact contact;
    if (compute_contact(a, model_.vertex_count(i), position(i), model_.equal_area_diameter[i], b,
                        model_.vertex_count(j), position(j), model_.equal_area_diameter[j],
                        std::min(model_.area[i], model_.area[j]), model_.Y, &contact, -1, def_.contact_law,
                        beam >= 0 ? model_.beam_section[beam] : 0.0))
      energy += contact.energy;
  }
  return energy;
}

Stability World::stability() const {
  // Each element (beam, or the overlap spring of a touching side) gives the largest eigenvalue
  // of M^-1/2 H M^-1/2 for its two polygons at rest. The global maximum lies between the largest
  // element value and the largest per-polygon sum of element values.
  const int n = model_.polygon_count;
  std::vector<double> node_sum(n, 0.0);
  double element_max = 0;
  for (int b = 0; b < model_.beam_count; ++b) {
    const int i = model_.beam_i[b], j = model_.beam_j[b];
    const double inv_sqrt_mass[6] = {1 / std::sqrt(model_.mass[i]),    1 / std::sqrt(model_.mass[i]),
                                     1 / std::sqrt(model_.inertia[i]), 1 / std::sqrt(model_.mass[j]),
                                     1 / std::sqrt(model_.mass[j]),    1 / std::sqrt(model_.inertia[j])};
    Eigen::Matrix<double, 6, 6> H = Eigen::Matrix<double, 6, 6>::Zero();
    if (def_.beams_enabled) {
      const BeamConstants& k = model_.beam[b];
      const double l0 = model_.beam_length[b];
      const Vec2 e = beam_direction0_[b], nrm = perp(e);
      Eigen::Matrix<double, 6, 1> g_l, g_i, g_j;  // gradients of l, theta_i, theta_j at rest
      g_l << -e.x(), -e.y(), 0, e.x(), e.y(), 0;
      g_i << nrm.x() / l0, nrm.y() / l0, 1, -nrm.x() / l0, -nrm.y() / l0, 0;
      g_j << nrm.x() / l0, nrm.y() / l0, 0, -nrm.x() / l0, -nrm.y() / l0, 1;
      const Eigen::Matrix<double, 6, 1> g_sum = g_i + g_j, g_diff = g_j - g_i;
      H += k.alpha * g_l * g_l.transpose() + k.beta * 0.25 * l0 * l0 * g_sum * g_sum.transpose() +
           (l0 * l0 / k.c) * g_diff * g_diff.transpose();
    }
    if (def_.contacts_enabled) {
      // Compressing the touching side: stiffness Y S / L_c (paper law) or Y S^2 / (L_c h)
      // (potential law, h = max(S, kHexagonSide L_c)) along the side normal, at its midpoint.
      const Vec2 nrm = model_.beam_side_normal[b];
      const Vec2 arm_i = model_.beam_side_midpoint[b] - model_.initial_position[i];
      const Vec2 arm_j = model_.beam_side_midpoint[b] - model_.initial_position[j];
      Eigen::Matrix<double, 6, 1> g;
      g << -nrm.x(), -nrm.y(), -cross(arm_i, nrm), nrm.x(), nrm.y(), cross(arm_j, nrm);
      const double inverse_length = 0.5 * (1 / model_.equal_area_diameter[i] + 1 / model_.equal_area_diameter[j]);
      const double side = model_.beam_section[b];
      const double h = std::max(side, kHexagonSide / inverse_length);  // potential law, sim/contact.h
      const double stiffness = def_.contact_law == ContactLaw::kPotential ? model_.Y * side * side * inverse_length / h
                                                                          : model_.Y * side * inverse_length;
      H += stiffness * g * g.transpose();
    }
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) H(r, c) *= inv_sqrt_mass[r] * inv_sqrt_mass[c];
    const double lambda =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(H, Eigen::EigenvaluesOnly).eigenvalues().maxCoeff();
    element_max = std::max(element_max, lambda);
    node_sum[i] += lambda;
    node_sum[j] += lambda;
  }
  if (plate_) {  // a polygon's side resting on the plate
    const std::vector<double> plate = plate_stability(model_, def_.contact_law);
    for (int k = 0; k < n; ++k) element_max = std::max(element_max, plate[k]), node_sum[k] += plate[k];
  }
  Stability s;
  s.dt = state_.dt;
  s.omega_lower = std::sqrt(element_max);
  s.omega_upper = std::sqrt(n ? *std::max_element(node_sum.begin(), node_sum.end()) : 0.0);
  return s;
}

}  // namespace fragsim
