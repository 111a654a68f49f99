// Sections: construction and state | step phases | diagnostics (energies, stability).
#include "sim/world.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>

#include "sim/contact.h"
#include "sim/gear.h"

namespace fragsim {
namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

// ---------------------------------------------------------------- construction and state

World::World(Model model, const PhysicsDef& def)
    : shared_model_(std::make_shared<const Model>(std::move(model))), model_(*shared_model_), def_(def) {
  const int n = model_.polygon_count, m = model_.beam_count;
  vertices_.resize(model_.local_vertices.size());
  force_x_.assign(n, 0);
  force_y_.assign(n, 0);
  torque_.assign(n, 0);
  beam_strain_.assign(m, 0);
  beam_theta_i_.assign(m, 0);
  beam_theta_j_.assign(m, 0);
  beam_ratio_.assign(m, 0);
  beam_direction0_.resize(m);
  for (int b = 0; b < m; ++b) beam_direction0_[b] = Vec2(std::cos(model_.beam_angle[b]), std::sin(model_.beam_angle[b]));
  reset();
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
  contact_work_ = broken_energy_ = contact_power_ = 0;
  last_breaks_.clear();
  profile_ = StepProfile{};
}

void World::set_velocity(int k, const Vec2& v, double omega) {
  state_.x[1][k] = v.x() * state_.dt;
  state_.y[1][k] = v.y() * state_.dt;
  state_.phi[1][k] = omega * state_.dt;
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

void World::step() {
  auto t0 = Clock::now();
  predict();
  profile_.predict += seconds_since(t0);
  last_breaks_.clear();
  evaluate_forces();
  t0 = Clock::now();
  correct();
  profile_.correct += seconds_since(t0);
  state_.time += state_.dt;
  state_.step += 1;
}

void World::predict() {
  gear_predict(state_.x);
  gear_predict(state_.y);
  gear_predict(state_.phi);
}

void World::evaluate_forces() {
  std::fill(force_x_.begin(), force_x_.end(), 0.0);
  std::fill(force_y_.begin(), force_y_.end(), 0.0);
  std::fill(torque_.begin(), torque_.end(), 0.0);
  contact_count_ = 0;
  contact_power_ = 0;
  if (def_.contacts_enabled) {
    auto t0 = Clock::now();
    update_geometry();
    profile_.geometry += seconds_since(t0);
    t0 = Clock::now();
    broad_phase_.find_pairs(state_.x[0].data(), state_.y[0].data(), model_.bounding_radius.data(),
                            model_.polygon_count, 0.0, &pairs_);
    profile_.broad_phase += seconds_since(t0);
    t0 = Clock::now();
    accumulate_contacts();
    profile_.contacts += seconds_since(t0);
  }
  auto t0 = Clock::now();
  if (def_.beams_enabled) accumulate_beams();
  profile_.beams += seconds_since(t0);
}

void World::update_geometry() {
  const int n = model_.polygon_count;
  for (int k = 0; k < n; ++k) world_vertices(k, &vertices_[model_.vertex_begin[k]]);
}

void World::accumulate_contacts() {
  const bool damping = def_.damping_enabled && def_.contact_damping_ratio > 0;
  const double inv_dt = 1.0 / state_.dt;
  for (const CandidatePair& pair : pairs_) {
    const int i = pair.i, j = pair.j;
    const int vi = model_.vertex_begin[i], vj = model_.vertex_begin[j];
    const Vec2 ci = position(i), cj = position(j);
    Contact contact;
    if (!compute_contact(&vertices_[vi], model_.vertex_count(i), ci, model_.equal_area_diameter[i],
                         &vertices_[vj], model_.vertex_count(j), cj, model_.equal_area_diameter[j],
                         std::min(model_.area[i], model_.area[j]), model_.Y, &contact))
      continue;
    ++contact_count_;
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
    force_x_[j] += force_j.x();
    force_y_[j] += force_j.y();
    torque_[j] += cross(arm_j, force_j);
    force_x_[i] -= force_j.x();
    force_y_[i] -= force_j.y();
    torque_[i] -= cross(arm_i, force_j);
    contact_power_ += f * approach;
  }
}

void World::accumulate_beams() {
  const bool damping = def_.damping_enabled && def_.beam_damping_ratio > 0;
  const double inv_dt = 1.0 / state_.dt;
  const int m = model_.beam_count;
  int intact = 0;
  for (int b = 0; b < m; ++b) {
    if (!state_.beam_intact[b]) continue;
    const int i = model_.beam_i[b], j = model_.beam_j[b];
    const Vec2 d(state_.x[0][j] - state_.x[0][i], state_.y[0][j] - state_.y[0][i]);
    const BeamEvaluation e = evaluate_beam(model_.beam[b], model_.beam_length[b], beam_direction0_[b], d,
                                           state_.phi[0][i], state_.phi[0][j]);
    const double ratio = breaking_ratio(e.strain, e.theta_i, e.theta_j, def_.t_eps, def_.t_theta);
    beam_strain_[b] = e.strain;
    beam_theta_i_[b] = e.theta_i;
    beam_theta_j_[b] = e.theta_j;
    beam_ratio_[b] = ratio;
    if (def_.breaking_enabled && breaks(ratio, e.strain, def_.break_mode)) {
      // Removed for good; its elastic energy counts as dissipated (MODEL.md section 2).
      state_.beam_intact[b] = 0;
      broken_energy_ += e.energy;
      const double s = e.strain / def_.t_eps;
      last_breaks_.push_back({state_.step + 1, state_.time + state_.dt, b, e.strain, e.theta_i, e.theta_j, s * s,
                              std::max(std::abs(e.theta_i), std::abs(e.theta_j)) / def_.t_theta,
                              0.5 * (position(i) + position(j))});
      continue;
    }
    ++intact;
    Vec2 force_j = e.force_j;
    if (damping) {
      const Vec2 unit = d.normalized();
      const Vec2 dv(state_.x[1][j] - state_.x[1][i], state_.y[1][j] - state_.y[1][i]);
      const double rate = dv.dot(unit) * inv_dt;  // dl/dt, cm/s
      const double reduced_mass = model_.mass[i] * model_.mass[j] / (model_.mass[i] + model_.mass[j]);
      force_j -= 2.0 * def_.beam_damping_ratio * std::sqrt(model_.beam[b].alpha * reduced_mass) * rate * unit;
    }
    force_x_[j] += force_j.x();
    force_y_[j] += force_j.y();
    torque_[j] += e.torque_j;
    force_x_[i] -= force_j.x();
    force_y_[i] -= force_j.y();
    torque_[i] += e.torque_i;
  }
  intact_beams_ = intact;
}

void World::correct() {
  const bool velocity_dependent =
      def_.damping_enabled && (def_.contact_damping_ratio > 0 || def_.beam_damping_ratio > 0);
  const double c0 = velocity_dependent ? kGearCorrectorVelocityDependent0 : kGearCorrector[0];
  const double half_dt2 = 0.5 * state_.dt * state_.dt;
  gear_correct(state_.x, force_x_.data(), model_.mass.data(), half_dt2, c0);
  gear_correct(state_.y, force_y_.data(), model_.mass.data(), half_dt2, c0);
  gear_correct(state_.phi, torque_.data(), model_.inertia.data(), half_dt2, c0);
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
    for (int b = 0; b < model_.beam_count; ++b) {
      if (!state_.beam_intact[b]) continue;
      const int i = model_.beam_i[b], j = model_.beam_j[b];
      e.beam += evaluate_beam(model_.beam[b], model_.beam_length[b], beam_direction0_[b], position(j) - position(i),
                              state_.phi[0][i], state_.phi[0][j])
                    .energy;
    }
  }
  e.contact_work = contact_work_;
  e.broken = broken_energy_;
  return e;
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
    const double inv_sqrt_mass[6] = {1 / std::sqrt(model_.mass[i]), 1 / std::sqrt(model_.mass[i]),
                                     1 / std::sqrt(model_.inertia[i]), 1 / std::sqrt(model_.mass[j]),
                                     1 / std::sqrt(model_.mass[j]), 1 / std::sqrt(model_.inertia[j])};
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
      // Compressing the touching side: stiffness Y S / L_c along the side normal, at its midpoint.
      const Vec2 nrm = model_.beam_side_normal[b];
      const Vec2 arm_i = model_.beam_side_midpoint[b] - model_.initial_position[i];
      const Vec2 arm_j = model_.beam_side_midpoint[b] - model_.initial_position[j];
      Eigen::Matrix<double, 6, 1> g;
      g << -nrm.x(), -nrm.y(), -cross(arm_i, nrm), nrm.x(), nrm.y(), cross(arm_j, nrm);
      const double stiffness = model_.Y * model_.beam_section[b] * 0.5 *
                               (1 / model_.equal_area_diameter[i] + 1 / model_.equal_area_diameter[j]);
      H += stiffness * g * g.transpose();
    }
    for (int r = 0; r < 6; ++r)
      for (int c = 0; c < 6; ++c) H(r, c) *= inv_sqrt_mass[r] * inv_sqrt_mass[c];
    const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>>(H, Eigen::EigenvaluesOnly)
                              .eigenvalues()
                              .maxCoeff();
    element_max = std::max(element_max, lambda);
    node_sum[i] += lambda;
    node_sum[j] += lambda;
  }
  Stability s;
  s.dt = state_.dt;
  s.omega_lower = std::sqrt(element_max);
  s.omega_upper = std::sqrt(n ? *std::max_element(node_sum.begin(), node_sum.end()) : 0.0);
  return s;
}

}  // namespace fragsim
