// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/scene.h"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace fragsim {
namespace {

// Removes cell `removed` from the tessellation; returns the sides it had (renumbered others).
std::vector<Tessellation::Side> remove_cell(Tessellation* t, int removed) {
  std::vector<Tessellation::Side> lost;
  std::vector<Tessellation::Side> kept;
  auto renumber = [removed](int k) { return k > removed ? k - 1 : k; };
  for (const auto& s : t->sides) {
    if (s.i == removed || s.j == removed) {
      lost.push_back(s);
      continue;
    }
    kept.push_back({renumber(s.i), renumber(s.j), s.p, s.q});
  }
  t->sides = std::move(kept);
  t->cells.erase(t->cells.begin() + removed);
  t->cell_x.erase(t->cell_x.begin() + removed);
  t->cell_y.erase(t->cell_y.begin() + removed);
  t->on_boundary.erase(t->on_boundary.begin() + removed);
  for (auto& s : lost) {
    const int other = s.i == removed ? s.j : s.i;
    s.i = removed;
    s.j = renumber(other);
  }
  return lost;
}

Vec2 cell_centroid(const std::vector<Vec2>& cell) {
  Vec2 c = Vec2::Zero();
  double twice = 0;
  for (size_t k = 0; k < cell.size(); ++k) {
    const double w = cross(cell[k], cell[(k + 1) % cell.size()]);
    twice += w;
    c += w * (cell[k] + cell[(k + 1) % cell.size()]);
  }
  return c / (3 * twice);
}

// A value the config accepts can still overflow (material.density = 1e308 makes the masses
// infinite) or underflow to zero in what is derived from it: refused here, naming the key,
// before anything is stepped.
[[noreturn]] void refuse(const char* key, double value, const char* unit, const std::string& what) {
  std::ostringstream m;
  m << key << " = " << value << " " << unit << " " << what;
  throw std::invalid_argument(m.str());
}

bool finite_positive(double v) { return std::isfinite(v) && v > 0; }

void check_model(const Model& m, const SceneDef& def) {
  for (int k = 0; k < m.polygon_count; ++k)
    if (!finite_positive(m.mass[k]) || !finite_positive(m.inertia[k])) {
      std::ostringstream mass;
      mass << m.mass[k];
      refuse("material.density", def.material.density, "g/cm^3",
             "gives polygon masses or moments of inertia that are not finite positive numbers (" + mass.str() + " g)");
    }
  for (const BeamConstants& b : m.beam)
    if (!finite_positive(b.alpha) || !finite_positive(b.beta) || !finite_positive(b.delta) || !finite_positive(b.c))
      refuse("material.E", def.material.E, "dyn/cm^2",
             "gives beam stiffnesses that are not finite positive numbers (the beam constants overflow)");
  // The stiffest overlap force per unit overlap is of order Y * t; its square enters omega^2.
  if (!std::isfinite(def.material.Y * def.material.Y * kThickness))
    refuse("material.Y", def.material.Y, "dyn/cm^2", "overflows the contact stiffness (Y^2 is not finite)");
}

// The initial velocities and energy, and the first evaluation of the forces, must be finite.
void check_initial_state(const World& world, const SceneDef& def, double input_energy) {
  const State& s = world.state();
  bool finite = std::isfinite(input_energy);
  for (const auto* a : {&s.x, &s.y, &s.phi})
    for (int order = 0; order < 3 && finite; ++order)
      for (double v : (*a)[order]) finite = finite && std::isfinite(v);
  if (finite) return;
  if (def.kind == SceneKind::kExplosion)
    refuse("explosion.energy", def.explosion.energy, "erg", "gives initial speeds or accelerations that overflow");
  if (def.kind == SceneKind::kImpact)
    refuse("impact.speed", def.impact.speed, "cm/s", "gives an initial energy or accelerations that overflow");
  if (def.kind == SceneKind::kPlate)
    refuse("plate.speed", def.plate.speed, "cm/s", "gives an initial energy or accelerations that overflow");
  refuse("uniaxial.speed", def.uniaxial.speed, "cm/s", "gives an initial state that overflows");
}

// The polygon nearest the disc centre is the explosive: removed from the tessellation with its
// sides, which are returned (their j renumbered); its centroid is scene->source.
std::vector<Tessellation::Side> remove_explosive(Tessellation* t, Scene* scene) {
  int nearest = 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < t->cells.size(); ++k) {
    const double d = cell_centroid(t->cells[k]).norm();
    if (d < best) best = d, nearest = static_cast<int>(k);
  }
  scene->source = cell_centroid(t->cells[nearest]);
  return remove_cell(t, nearest);
}

// The explosion: v_k = C S_k / m_k along the outward normal of the common side with the removed
// explosive; sum 1/2 m v^2 = E0.
void kick_explosion(World& world, const std::vector<Tessellation::Side>& explosive_sides, const SceneDef& def,
                    Scene* scene) {
  const Model& m = world.model();
  if (explosive_sides.empty()) throw std::invalid_argument("the explosive polygon has no neighbours");
  double sum = 0;
  for (const auto& s : explosive_sides) {
    const double S = (s.q - s.p).norm();
    sum += S * S / m.mass[s.j];
  }
  const double C = std::sqrt(2 * def.explosion.energy / sum);
  for (const auto& s : explosive_sides) {
    const double S = (s.q - s.p).norm();
    Vec2 normal = perp(s.q - s.p).normalized();
    if (normal.dot(0.5 * (s.p + s.q) - scene->source) < 0) normal = -normal;
    const double speed = C * S / m.mass[s.j];  // cm/s
    world.set_velocity(s.j, speed * normal, 0);
    scene->kicked.push_back(s.j);
    scene->kicked_mean_speed += speed;
    scene->kicked_rms_speed += speed * speed;
  }
  scene->kicked_mean_speed /= explosive_sides.size();
  scene->kicked_rms_speed = std::sqrt(scene->kicked_rms_speed / explosive_sides.size());
  scene->input_energy = def.explosion.energy;
}

// Uniaxial loading: the layers at the bottom and the top are driven apart (or together), the
// free lateral sides recorded.
void drive_uniaxial(World& world, const SceneDef& def, Scene* scene) {
  const Model& m = world.model();
  const double half_width = 0.5 * def.lattice.width, half_height = 0.5 * def.lattice.height;
  for (int k = 0; k < m.polygon_count; ++k) {
    const Vec2 p = m.initial_position[k];
    if (p.y() < -half_height + def.uniaxial.layer)
      scene->bottom.push_back(k);
    else if (p.y() > half_height - def.uniaxial.layer)
      scene->top.push_back(k);
    else if (m.on_boundary[k] && p.x() < -half_width + def.lattice.cell)
      scene->left.push_back(k);
    else if (m.on_boundary[k] && p.x() > half_width - def.lattice.cell)
      scene->right.push_back(k);
  }
  if (scene->bottom.empty() || scene->top.empty() || scene->left.empty() || scene->right.empty())
    throw std::invalid_argument("the uniaxial sample is too small for its driven layers (uniaxial.layer)");
  const double v = def.uniaxial.compression ? -def.uniaxial.speed : def.uniaxial.speed;
  world.drive_y(scene->bottom, -v, def.uniaxial.ramp_time);
  world.drive_y(scene->top, v, def.uniaxial.ramp_time);
}

// The plate: its surface through the lowest vertex (touching, no overlap); the whole solid moves
// towards it at plate.speed, plate.angle from the normal.
void throw_at_plate(World& world, const SceneDef& def, Scene* scene) {
  const Model& m = world.model();
  Vec2 lowest(0, std::numeric_limits<double>::infinity());
  for (int k = 0; k < m.polygon_count; ++k)
    for (int v = m.vertex_begin[k]; v < m.vertex_begin[k + 1]; ++v) {
      const Vec2 p = m.initial_position[k] + m.local_vertices[v];
      if (p.y() < lowest.y()) lowest = p;
    }
  Plate plate;
  plate.point = lowest;
  plate.normal = Vec2(0, 1);
  world.set_plate(plate);
  const Vec2 velocity = def.plate.speed * Vec2(std::sin(def.plate.angle), -std::cos(def.plate.angle));
  for (int k = 0; k < m.polygon_count; ++k) {
    world.set_velocity(k, velocity, 0);
    scene->kicked.push_back(k);
  }
  scene->source = lowest;
  scene->input_energy = 0.5 * m.total_mass() * def.plate.speed * def.plate.speed;
}

// The impact: the boundary polygon nearest the middle of the lower side moves into the block.
void launch_projectile(World& world, const SceneDef& def, Scene* scene) {
  const Model& m = world.model();
  const double half_height =
      def.lattice.shape == SolidShape::kDisc ? 0.5 * def.lattice.diameter : 0.5 * def.lattice.height;
  const Vec2 target(0, -half_height);
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int k = 0; k < m.polygon_count; ++k) {
    if (!m.on_boundary[k]) continue;
    const double d = (m.initial_position[k] - target).norm();
    if (d < best_d) best_d = d, best = k;
  }
  if (best < 0) throw std::invalid_argument("the block has no boundary polygon");
  world.set_velocity(best, Vec2(0, def.impact.speed), 0);
  scene->driven_polygon = best;
  scene->kicked.push_back(best);
  scene->source = m.initial_position[best];
  scene->input_energy = 0.5 * m.mass[best] * def.impact.speed * def.impact.speed;
}

}  // namespace

Scene build_scene(const SceneDef& def, int threads) {
  Tessellation t = build_lattice(def.lattice);
  if (t.cells.size() < 2) throw std::invalid_argument("the solid has fewer than 2 polygons");
  Scene scene;
  std::vector<Tessellation::Side> explosive_sides;
  if (def.kind == SceneKind::kExplosion) explosive_sides = remove_explosive(&t, &scene);
  Model model = build_model(t, def.material.density, def.material.E, def.material.Y, def.lattice.cell);
  t = Tessellation{};  // peak memory: the model holds everything now
  check_model(model, def);
  scene.world = std::make_unique<World>(std::move(model), def.physics, threads);
  World& world = *scene.world;
  switch (def.kind) {
    case SceneKind::kExplosion:
      kick_explosion(world, explosive_sides, def, &scene);
      break;
    case SceneKind::kUniaxial:
      drive_uniaxial(world, def, &scene);
      break;
    case SceneKind::kPlate:
      throw_at_plate(world, def, &scene);
      break;
    case SceneKind::kImpact:
      launch_projectile(world, def, &scene);
      break;
  }
  check_initial_state(world, def, scene.input_energy);  // the velocities
  try {
    world.initialize();
  } catch (const std::runtime_error&) {  // the broad phase met a non-finite position
  }
  check_initial_state(world, def, scene.input_energy);  // the first forces and accelerations
  return scene;
}

}  // namespace fragsim
