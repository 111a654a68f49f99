// SPDX-License-Identifier: GPL-3.0-or-later
// The rigid plate (sim/plate.h): the half-plane clip against exact rational arithmetic, the force
// law against the polygon pairs' and against the gradient of its potential, a polygon dropped on
// the plate (energy and tangential momentum), the broad phase and the stability estimate.
#include "sim/plate.h"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/contact.h"
#include "sim/model.h"
#include "sim/polygon.h"
#include "sim/random.h"
#include "sim/world.h"

namespace fragsim {
namespace {

// A random convex polygon: n points on an ellipse (semi-axes a, b, rotated), at sorted random
// angles, around centre c. CCW.
std::vector<Vec2> random_convex(Random& rng, int n, const Vec2& c, double a, double b) {
  std::vector<double> angle(n);
  for (double& t : angle) t = 2 * M_PI * rng.uniform();
  std::sort(angle.begin(), angle.end());
  const double tilt = 2 * M_PI * rng.uniform();
  std::vector<Vec2> v;
  for (double t : angle)
    v.push_back(c + rotate(Vec2(a * std::cos(t), b * std::sin(t)), std::cos(tilt), std::sin(tilt)));
  return v;
}

double polygon_area(const std::vector<Vec2>& v) {
  double twice = 0;
  for (size_t k = 0; k < v.size(); ++k) twice += cross(v[k], v[(k + 1) % v.size()]);
  return 0.5 * twice;
}

// The exact area and centroid of polygon v intersected with the half-plane (x - p) . n < 0, in
// rational arithmetic from the doubles as given (GMP): the clip without round-off.
struct ExactClip {
  mpq_class area, cx, cy;
};
ExactClip exact_clip(const std::vector<Vec2>& v, const Plate& plate) {
  const size_t n = v.size();
  std::vector<mpq_class> x(n), y(n), s(n);
  const mpq_class px(plate.point.x()), py(plate.point.y()), nx(plate.normal.x()), ny(plate.normal.y());
  for (size_t k = 0; k < n; ++k) {
    x[k] = v[k].x(), y[k] = v[k].y();
    s[k] = (x[k] - px) * nx + (y[k] - py) * ny;
  }
  std::vector<mpq_class> ox, oy;
  for (size_t k = 0; k < n; ++k) {
    const size_t j = (k + 1) % n;
    if (s[k] < 0) ox.push_back(x[k]), oy.push_back(y[k]);
    if ((s[k] < 0) != (s[j] < 0)) {
      const mpq_class t = s[k] / (s[k] - s[j]);
      ox.push_back(x[k] + t * (x[j] - x[k]));
      oy.push_back(y[k] + t * (y[j] - y[k]));
    }
  }
  ExactClip e;
  for (size_t k = 0; k < ox.size(); ++k) {
    const size_t j = (k + 1) % ox.size();
    const mpq_class w = ox[k] * oy[j] - ox[j] * oy[k];
    e.area += w;
    e.cx += w * (ox[k] + ox[j]);
    e.cy += w * (oy[k] + oy[j]);
  }
  if (e.area != 0) e.cx /= 3 * e.area, e.cy /= 3 * e.area;
  e.area /= 2;
  return e;
}

// A random unit normal and a line through the polygon's bounding box.
Plate random_plate(Random& rng, const std::vector<Vec2>& v) {
  Vec2 lo = v[0], hi = v[0];
  for (const Vec2& p : v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  Plate plate;
  const double t = 2 * M_PI * rng.uniform();
  plate.normal = Vec2(std::cos(t), std::sin(t));
  plate.point = lo + Vec2(rng.uniform() * (hi - lo).x(), rng.uniform() * (hi - lo).y());
  return plate;
}

// Polygons of 3 to 12 vertices, 1 cm (a lattice cell) to 100 cm, placed up to 1e3 cm from the
// origin, cut by random lines: the double clip's area and centroid agree with the exact ones.
// Round-off bound: the intersection points carry a relative error of a few eps = 2.2e-16 in
// coordinates of size |c| + size, so the area's absolute error is ~ eps (|c| + size) size;
// relative to the polygon's area that is ~ eps (1 + |c| / size) <= 1e3 eps = 2.2e-13 here, so
// the test asks for 1e-12 of the polygon's area (and of the overlap's, where the overlap is at
// least a thousandth of the polygon).
TEST(PlateClip, AgreesWithExactHalfPlaneIntersection) {
  Random rng(25);
  double worst_area = 0, worst_relative = 0, worst_centroid = 0;
  int with_overlap = 0, contained = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int n = 3 + static_cast<int>(rng.uniform() * 10);
    const double size = std::pow(10.0, 2 * rng.uniform());  // cm, 1 to 100
    const Vec2 c(1e3 * (rng.uniform() - 0.5), 1e3 * (rng.uniform() - 0.5));
    const std::vector<Vec2> v = random_convex(rng, n, c, size, size * (0.2 + 0.8 * rng.uniform()));
    const double area = polygon_area(v);
    if (!(area > 1e-6 * size * size)) continue;
    Plate plate = random_plate(rng, v);
    if (trial % 50 == 0) plate.point = c + 10 * size * plate.normal;  // wholly inside the plate
    PlateOverlap overlap;
    const bool hit = clip_by_plate(v.data(), n, plate, &overlap);
    const ExactClip exact = exact_clip(v, plate);
    const double exact_area = exact.area.get_d();
    worst_area = std::max(worst_area, std::abs(overlap.area - exact_area) / area);
    if (!hit) {
      EXPECT_LT(exact_area, 1e-12 * area) << "trial " << trial;
      continue;
    }
    ++with_overlap;
    contained += overlap.crossing_count == 0;
    EXPECT_TRUE(overlap.crossing_count == 2 || overlap.crossing_count == 0);
    if (exact_area > 1e-3 * area)
      worst_relative = std::max(worst_relative, std::abs(overlap.area - exact_area) / exact_area);
    // The centroid's error is that of the points, ~ eps (|c| + size): relative to size.
    if (exact_area > 1e-3 * area)
      worst_centroid =
          std::max(worst_centroid, (overlap.centroid - Vec2(exact.cx.get_d(), exact.cy.get_d())).norm() / size);
  }
  std::printf(
      "plate clip vs exact: %d overlaps (%d contained); worst |dA| / A_polygon %.2e, |dA| / A_overlap %.2e, "
      "|d centroid| / size %.2e\n",
      with_overlap, contained, worst_area, worst_relative, worst_centroid);
  EXPECT_GT(with_overlap, 2000);
  EXPECT_GT(contained, 20);
  EXPECT_LT(worst_area, 1e-12);
  EXPECT_LT(worst_relative, 1e-12);
  EXPECT_LT(worst_centroid, 1e-12);
}

// The crossings lie on the plate's line, P1 where the CCW boundary enters the plate.
TEST(PlateClip, CrossingsLieOnTheSurface) {
  const std::vector<Vec2> square = {{0, 0}, {2, 0}, {2, 2}, {0, 2}};
  Plate plate;
  plate.point = Vec2(0, 0.5);
  PlateOverlap overlap;
  ASSERT_TRUE(clip_by_plate(square.data(), 4, plate, &overlap));
  EXPECT_DOUBLE_EQ(overlap.area, 1.0);  // 2 x 0.5 cm
  EXPECT_EQ(overlap.crossing_count, 2);
  EXPECT_EQ(overlap.first_crossing, Vec2(0, 0.5));   // down the left side into the plate
  EXPECT_EQ(overlap.second_crossing, Vec2(2, 0.5));  // up the right side out of it
  EXPECT_DOUBLE_EQ(overlap.centroid.y(), 0.25);
  // Resting on the surface (touching along a side): no overlap.
  plate.point = Vec2(0, 0);
  EXPECT_FALSE(clip_by_plate(square.data(), 4, plate, &overlap));
}

// A square pressed face-first into plates at several angles: the force is along the plate's
// normal and acts on the face's axis (no torque), with the magnitude of each law written out:
// paper Y A / L_c, potential Y A |P1P2| / (L_c h), L_c = 2 r, h = kHexagonSide L_c (sim/plate.h).
TEST(PlateContact, FlatFaceForceIsPerpendicularToThePlate) {
  const double side = 1.0, depth = 0.01, Y = 1e10;  // cm, cm, dyn/cm^2
  const double r = 2 * side / std::sqrt(M_PI);      // equal-area diameter
  for (double angle_deg : {0.0, 17.0, 90.0, 143.0, 251.0}) {
    const double t = angle_deg * M_PI / 180;
    const Vec2 normal(std::sin(t), -std::cos(t));  // the plate below the square (rotated by t)
    std::vector<Vec2> square;
    for (const Vec2& local : {Vec2(-0.5, -0.5), Vec2(0.5, -0.5), Vec2(0.5, 0.5), Vec2(-0.5, 0.5)})
      square.push_back(Vec2(3, -2) + rotate(local * side, std::cos(t), std::sin(t)));
    Plate plate;
    plate.normal = -normal;  // out of the plate, towards the square
    plate.point = Vec2(3, -2) + normal * (0.5 * side - depth);
    for (ContactLaw law : {ContactLaw::kPaper, ContactLaw::kPotential}) {
      Contact c;
      ASSERT_TRUE(compute_plate_contact(square.data(), 4, r, side * side, Y, plate, law, &c));
      EXPECT_EQ(c.kind, ContactKind::kTwoCrossings);
      EXPECT_EQ(c.normal, plate.normal);  // exactly the plate's normal: no tangential force
      EXPECT_NEAR(c.area, side * depth, 1e-14);
      // On the square's axis through its centre: torque arm x normal = 0.
      EXPECT_NEAR(cross(c.point - Vec2(3, -2), c.normal), 0, 1e-14);
      const double lc = 2 * r;
      const double expected =
          law == ContactLaw::kPaper ? Y * side * depth / lc : Y * side * depth * side / (lc * kHexagonSide * lc);
      EXPECT_NEAR(c.force, expected, 1e-12 * expected) << angle_deg;
    }
  }
}

// The plate is the limit of a large polygon: a random polygon against a 1e5 cm square under the
// pairs' law (sim/contact.h) gets the same force, point and normal up to the large polygon's
// finite r: 1/L_c differs by r_i / r_box ~ 1e-5.
TEST(PlateContact, MatchesAPairWithAVeryLargePolygon) {
  Random rng(7);
  const double big = 1e5;  // cm
  const std::vector<Vec2> box = {{-big, -2 * big}, {big, -2 * big}, {big, 0}, {-big, 0}};
  const double r_box = 2 * std::sqrt(polygon_area(box) / M_PI);
  Plate plate;  // the box's top side: y = 0, normal +y
  int compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 4 + static_cast<int>(rng.uniform() * 6);
    const std::vector<Vec2> v = random_convex(rng, n, Vec2(0, 0.3 * (rng.uniform() - 0.2)), 0.6, 0.45);
    const double area = polygon_area(v);
    Vec2 centroid = Vec2::Zero();
    {
      double twice = 0;
      for (int k = 0; k < n; ++k) {
        const double w = cross(v[k], v[(k + 1) % n]);
        twice += w;
        centroid += w * (v[k] + v[(k + 1) % n]);
      }
      centroid /= 3 * twice;
    }
    const double r = 2 * std::sqrt(area / M_PI);
    for (ContactLaw law : {ContactLaw::kPaper, ContactLaw::kPotential}) {
      Contact pair, on_plate;
      const bool hit_pair =
          compute_contact(box.data(), 4, Vec2(0, -big), r_box, v.data(), n, centroid, r, area, 1e10, &pair, -1, law);
      const bool hit_plate = compute_plate_contact(v.data(), n, r, area, 1e10, plate, law, &on_plate);
      ASSERT_EQ(hit_pair, hit_plate) << trial;
      if (!hit_plate || on_plate.kind != ContactKind::kTwoCrossings) continue;
      ++compared;
      EXPECT_NEAR(on_plate.area, pair.area, 1e-9 * area);
      EXPECT_NEAR(on_plate.force, pair.force, 3e-5 * pair.force) << trial;
      EXPECT_LT((on_plate.normal - pair.normal).norm(), 1e-9);
      // The same line of action (the potential pair law places its point on it nearest the centroid).
      EXPECT_LT(std::abs(cross(on_plate.point - pair.point, on_plate.normal)), 1e-9);
    }
  }
  EXPECT_GT(compared, 100);
}

// Under the potential law the force and torque are minus the gradient of V with respect to the
// polygon's x, y and angle: central differences with step 1e-6 cm (error ~ step^2 V''' ~ 1e-12
// relative, round-off ~ eps V / step ~ 1e-10 relative) agree to 1e-6.
TEST(PlateContact, PotentialForceIsTheGradientOfV) {
  Random rng(11);
  const double Y = 1e10;
  int checked = 0;
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 4 + static_cast<int>(rng.uniform() * 6);
    const std::vector<Vec2> local = random_convex(rng, n, Vec2(0, 0), 0.6, 0.4);
    double twice = 0;
    Vec2 centroid = Vec2::Zero();
    for (int k = 0; k < n; ++k) {
      const double w = cross(local[k], local[(k + 1) % n]);
      twice += w, centroid += w * (local[k] + local[(k + 1) % n]);
    }
    centroid /= 3 * twice;
    const double area = 0.5 * twice, r = 2 * std::sqrt(area / M_PI);
    Plate plate;
    plate.normal = Vec2(0.3, 1).normalized();
    plate.point = centroid + Vec2(0.1, -0.2);
    auto placed = [&](double dx, double dy, double dphi) {
      std::vector<Vec2> v;
      for (const Vec2& p : local)
        v.push_back(centroid + Vec2(dx, dy) + rotate(p - centroid, std::cos(dphi), std::sin(dphi)));
      return v;
    };
    auto energy = [&](double dx, double dy, double dphi) {
      const std::vector<Vec2> v = placed(dx, dy, dphi);
      Contact c;
      return compute_plate_contact(v.data(), n, r, area, Y, plate, ContactLaw::kPotential, &c) ? c.energy : 0.0;
    };
    Contact c;
    const std::vector<Vec2> v = placed(0, 0, 0);
    if (!compute_plate_contact(v.data(), n, r, area, Y, plate, ContactLaw::kPotential, &c) ||
        c.kind != ContactKind::kTwoCrossings || c.area < 1e-3 * area)
      continue;
    ++checked;
    const double h = 1e-6;
    const Vec2 force = c.force * c.normal;
    const double torque = cross(c.point - centroid, force);
    const double fx = -(energy(h, 0, 0) - energy(-h, 0, 0)) / (2 * h);
    const double fy = -(energy(0, h, 0) - energy(0, -h, 0)) / (2 * h);
    const double tz = -(energy(0, 0, h) - energy(0, 0, -h)) / (2 * h);
    const double scale = force.norm();
    EXPECT_NEAR(force.x(), fx, 1e-6 * scale) << trial;
    EXPECT_NEAR(force.y(), fy, 1e-6 * scale) << trial;
    EXPECT_NEAR(torque, tz, 1e-6 * scale * r) << trial;
  }
  EXPECT_GT(checked, 30);
}

// One polygon as a model (no beams).
Model single_polygon(const std::vector<Vec2>& cell) {
  Tessellation t;
  t.cells = {cell};
  t.cell_x = {0};
  t.cell_y = {0};
  t.on_boundary = {1};
  return build_model(t, 5.0, 5e9, 1e10, 1.07);
}

struct Drop {
  double energy_error = 0;      // |E_end - E_0| / E_0 (K + V, V = 0 before and after)
  double normal_ratio = 0;      // v_n after / v_n before (-1 for an elastic rebound)
  double tangential_drift = 0;  // |p_t after - p_t before| / |p|
  int contact_steps = 0;
};

// A hexagon-like cell of a lattice (1.07 cm) falling at 200 m/s, 30 degrees from the normal of a
// plate tilted by 20 degrees, spinning at 1000 rad/s; stepped until it has left the plate.
Drop drop(ContactLaw law, double dt, double spin = 1000, double speed = 2e4, bool square = false) {
  std::vector<Vec2> cell = {{0.0, -0.6}, {0.55, -0.35}, {0.6, 0.25}, {0.1, 0.62}, {-0.5, 0.4}, {-0.58, -0.2}};
  if (square) cell = {{-0.5, -0.5}, {0.5, -0.5}, {0.5, 0.5}, {-0.5, 0.5}};
  PhysicsDef def;
  def.dt = dt;
  def.contact_law = law;
  def.beams_enabled = false;
  World world(single_polygon(cell), def);
  Plate plate;
  const double tilt = square ? 0.0 : 20 * M_PI / 180;
  plate.normal = Vec2(-std::sin(tilt), std::cos(tilt));
  plate.point = world.position(0) - 0.9 * plate.normal;  // 0.9 cm: above the polygon (radius < 0.85)
  world.set_plate(plate);
  const Vec2 tangent(plate.normal.y(), -plate.normal.x());
  const double incidence = 30 * M_PI / 180;
  const Vec2 v0 = speed * (std::sin(incidence) * tangent - std::cos(incidence) * plate.normal);
  world.set_velocity(0, v0, spin);
  world.initialize();
  const double m = world.model().mass[0];
  const double e0 = world.energies().kinetic();
  Drop d;
  bool touched = false;
  for (int s = 0; s < 200000; ++s) {
    world.step();
    if (world.plate_contact_count() > 0) ++d.contact_steps, touched = true;
    if (touched && world.plate_contact_count() == 0 && plate.height(world.position(0)) > 0.9) break;
  }
  const Vec2 v1 = world.velocity(0);
  d.energy_error = std::abs(world.energies().kinetic() - e0) / e0;
  d.normal_ratio = v1.dot(plate.normal) / v0.dot(plate.normal);
  d.tangential_drift = std::abs(m * (v1 - v0).dot(tangent)) / (m * speed);
  return d;
}

// Dropped under the potential law, the polygon rebounds elastically: K after = K before, to the
// integrator's error. Three drops at 30 degrees from the normal: the hexagon-like cell at 200 m/s
// on a plate tilted by 20 degrees, the same spinning at 1000 rad/s, a unit square falling flat.
// The contact lasts ~60-120 steps at 1e-6 s. The force's derivative jumps whenever a vertex
// crosses the surface, at a random phase of the time grid, so the 5th-order Gear scheme falls to
// low order there and the error is not a smooth function of dt (measured: 1.8e-4, 1.8e-5,
// 2.1e-6, 3.2e-8, 4.5e-7 for dt = 2e-6 ... 1.25e-7 s without spin). The test asks for an error
// below 1e-4 at the paper's dt (the pairs' energy test, World.PotentialContactLawConservesEnergy,
// allows 2e-3) and at least first order in the envelope: the largest error at dt = 2.5e-7 and
// 1.25e-7 s is below 1/8 of the largest at 2e-6 and 1e-6 s (8 times smaller steps). The plate is
// frictionless: the tangential momentum is unchanged to round-off (the force is f * normal;
// rounding the normal's components leaves ~1e-16 f along the tangent per step).
TEST(PlateWorld, DropOnPlateReboundsWithItsEnergy) {
  struct Case {
    const char* name;
    double spin, speed;  // rad/s, cm/s
    bool square;
  };
  for (const Case& c :
       {Case{"cell", 0, 2e4, false}, Case{"spinning cell", 1000, 2e4, false}, Case{"flat square", 0, 2e4, true}}) {
    double coarse = 0, fine = 0, at_paper_dt = 0;
    for (double dt : {2e-6, 1e-6, 2.5e-7, 1.25e-7}) {
      const Drop d = drop(ContactLaw::kPotential, dt, c.spin, c.speed, c.square);
      std::printf("%s, dt %.3g s: |dE|/E %.2e over %d contact steps, v_n after / before %.6f, tangential drift %.1e\n",
                  c.name, dt, d.energy_error, d.contact_steps, d.normal_ratio, d.tangential_drift);
      EXPECT_GT(d.contact_steps, 5);
      EXPECT_LT(d.normal_ratio, -0.9);  // it bounced back
      EXPECT_LT(d.tangential_drift, 1e-12);
      (dt >= 1e-6 ? coarse : fine) = std::max(dt >= 1e-6 ? coarse : fine, d.energy_error);
      if (dt == 1e-6) at_paper_dt = d.energy_error;
    }
    EXPECT_LT(at_paper_dt, 1e-4) << c.name;
    EXPECT_LT(fine, coarse / 8) << c.name;
  }
  // The paper's law is not conservative for the plate either (its point, the chord's midpoint,
  // moves along the surface as the depth changes, unless the face is symmetric); frictionless all
  // the same.
  const Drop paper = drop(ContactLaw::kPaper, 1e-6, 1000);
  std::printf("paper law, spinning cell: |dE|/E %.2e, v_n after / before %.6f\n", paper.energy_error,
              paper.normal_ratio);
  EXPECT_LT(paper.tangential_drift, 1e-12);
}

// The broad phase keeps every polygon that reaches into the plate.
TEST(PlateWorld, BroadPhaseKeepsEveryPolygonThatReachesThePlate) {
  Random rng(3);
  Tessellation t;
  for (int k = 0; k < 400; ++k) {
    t.cells.push_back(random_convex(rng, 5 + k % 5, Vec2(40 * rng.uniform(), 40 * rng.uniform() - 5), 0.6, 0.4));
    t.cell_x.push_back(k), t.cell_y.push_back(0), t.on_boundary.push_back(1);
  }
  const Model model = build_model(t, 5.0, 5e9, 1e10, 1.07);
  std::vector<double> x, y;
  for (const Vec2& p : model.initial_position) x.push_back(p.x()), y.push_back(p.y());
  Plate plate;
  plate.normal = Vec2(0.2, 1).normalized();
  std::vector<int> candidates;
  plate_candidates(model, x.data(), y.data(), plate, &candidates);
  int reaching = 0;
  for (int k = 0; k < model.polygon_count; ++k) {
    bool reaches = false;
    for (int v = model.vertex_begin[k]; v < model.vertex_begin[k + 1]; ++v)
      reaches |= plate.height(model.initial_position[k] + model.local_vertices[v]) < 0;
    reaching += reaches;
    if (reaches) {
      EXPECT_TRUE(std::binary_search(candidates.begin(), candidates.end(), k)) << k;
    }
  }
  EXPECT_GT(reaching, 10);                                  // not vacuous
  EXPECT_LT(candidates.size(), 0.5 * model.polygon_count);  // and it does sift
}

// A square on the plate: omega^2 = k / m (its sides' midpoints lie on its axes: no lever), with
// k = Y S / L_c (paper) or Y S^2 / (L_c h) (potential).
TEST(PlateWorld, StabilityEstimateCoversThePlate) {
  const double side = 1.0;
  const Model model = single_polygon({{0, 0}, {side, 0}, {side, side}, {0, side}});
  for (ContactLaw law : {ContactLaw::kPaper, ContactLaw::kPotential}) {
    PhysicsDef def;
    def.contact_law = law;
    World world(model, def);
    EXPECT_EQ(world.stability().omega_lower, 0);  // no beams, no neighbours
    world.set_plate(Plate{});
    const double lc = 2 * 2 * side / std::sqrt(M_PI), m = 5.0 * side * side;
    const double k = law == ContactLaw::kPaper ? 1e10 * side / lc : 1e10 * side * side / (lc * kHexagonSide * lc);
    EXPECT_NEAR(world.stability().omega_lower, std::sqrt(k / m), 1e-9 * std::sqrt(k / m));
    EXPECT_NEAR(world.stability().omega_upper, std::sqrt(k / m), 1e-9 * std::sqrt(k / m));
  }
}

}  // namespace
}  // namespace fragsim
