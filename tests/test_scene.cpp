// SPDX-License-Identifier: GPL-3.0-or-later
// Initial conditions (sim/scene.h): the explosion's kick and the impact's projectile.
#include "sim/scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace fragsim {
namespace {

// docs/model.md#explosion: v_k = C S_k/m_k along the outward side normal; sum 1/2 m v^2 = E0 and the
// total momentum is zero (the side normals times lengths of a closed polygon sum to zero).
TEST(Scene, ExplosionKickHasEnergyE0AndZeroMomentum) {
  SceneDef def;  // the paper's disc
  Scene scene = build_scene(def);
  const World& w = *scene.world;
  ASSERT_GE(scene.kicked.size(), 4u);
  double energy = 0, speed = 0;
  Vec2 momentum = Vec2::Zero();
  double momentum_scale = 0;
  for (int k : scene.kicked) {
    const double m = w.model().mass[k];
    energy += 0.5 * m * w.velocity(k).squaredNorm();
    momentum += m * w.velocity(k);
    momentum_scale += m * w.velocity(k).norm();
    speed += w.velocity(k).norm() / static_cast<double>(scene.kicked.size());
    // Outward: away from the explosive's centre.
    EXPECT_GT(w.velocity(k).dot(w.position(k) - scene.source), 0);
  }
  EXPECT_NEAR(energy, def.explosion.energy, 1e-12 * def.explosion.energy);
  EXPECT_LT(momentum.norm(), 1e-12 * momentum_scale);
  // docs/model.md#explosion: ~6 neighbours of ~5.7 g give a mean speed ~170 m/s (paper: ~200 m/s).
  std::printf("explosion: %zu neighbours, mean speed %.1f m/s\n", scene.kicked.size(), speed / 100);
  EXPECT_GT(speed, 120e2);
  EXPECT_LT(speed, 230e2);
  // The explosive polygon is gone: one polygon fewer than the lattice.
  EXPECT_EQ(w.model().polygon_count, static_cast<int>(build_lattice(def.lattice).cells.size()) - 1);
}

TEST(Scene, ImpactDrivesLowerMiddlePolygonUpwards) {
  SceneDef def;
  def.kind = SceneKind::kImpact;
  def.lattice.shape = SolidShape::kBlock;
  Scene scene = build_scene(def);
  const World& w = *scene.world;
  ASSERT_GE(scene.driven_polygon, 0);
  const Vec2 p = w.position(scene.driven_polygon);
  EXPECT_LT(std::abs(p.x()), def.lattice.cell);                   // middle of the side
  EXPECT_LT(p.y() + 0.5 * def.lattice.height, def.lattice.cell);  // on the lower side
  EXPECT_DOUBLE_EQ(w.velocity(scene.driven_polygon).y(), def.impact.speed);
  EXPECT_EQ(w.velocity(scene.driven_polygon).x(), 0.0);
  EXPECT_NEAR(scene.input_energy, 0.5 * w.model().mass[scene.driven_polygon] * 4e4 * 4e4, 1e-6);
}

TEST(Scene, SameSeedSameSolid) {
  SceneDef def;
  def.lattice.diameter = 20;
  Scene a = build_scene(def), b = build_scene(def);
  EXPECT_EQ(a.world->model().local_vertices, b.world->model().local_vertices);
  def.lattice.seed = 2;
  Scene c = build_scene(def);
  EXPECT_NE(a.world->model().local_vertices, c.world->model().local_vertices);
}

// docs/plate.md: the plate's surface touches the disc's lowest vertex (no overlap at t = 0) and
// every polygon moves with the same velocity, speed at the angle from the normal towards the
// plate; the input energy is 1/2 M v^2.
TEST(Scene, PlateTouchesTheLowestVertexAndTheDiscMovesAsOne) {
  SceneDef def;
  def.kind = SceneKind::kPlate;
  def.lattice.diameter = 12;
  def.plate.speed = 2500;
  def.plate.angle = 30 * M_PI / 180;
  Scene scene = build_scene(def);
  const World& w = *scene.world;
  ASSERT_TRUE(w.plate().has_value());
  const Plate& plate = *w.plate();
  double lowest = INFINITY;
  std::vector<Vec2> v(kMaxPolygonVertices);
  for (int k = 0; k < w.model().polygon_count; ++k) {
    w.world_vertices(k, v.data());
    for (int q = 0; q < w.model().vertex_count(k); ++q) lowest = std::min(lowest, plate.height(v[q]));
    EXPECT_LT((w.velocity(k) - 2500 * Vec2(0.5, -std::sqrt(3) / 2)).norm(), 1e-9);
  }
  EXPECT_EQ(lowest, 0);  // touching: the surface goes through the lowest vertex
  EXPECT_EQ(plate.height(scene.source), 0);
  EXPECT_EQ(w.plate_contact_count(), 0);
  EXPECT_NEAR(scene.input_energy, 0.5 * w.model().total_mass() * 2500 * 2500, 1e-12 * scene.input_energy);
  EXPECT_EQ(static_cast<int>(scene.kicked.size()), w.model().polygon_count);
}

}  // namespace
}  // namespace fragsim
