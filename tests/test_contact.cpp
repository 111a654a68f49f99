// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of sim/contact.h: the overlap repulsion of docs/model.md#contacts (paper eq. 2),
// F = Y A / L_c with 1/L_c = (1/r_i + 1/r_j)/2, for each of the three geometric cases
// (two crossings, more than two, containment) and for touching neighbours. The overlap
// geometry of each configuration is worked out by hand in test_clip.cpp; the numbers below
// follow from it.
#include "sim/contact.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "sim/clip.h"
#include "sim/polygon.h"

namespace fragsim {
namespace {

using Polygon = std::vector<Vec2>;

constexpr double kY = 1e10;  // dyn/cm^2, the paper's grain Young modulus

Polygon rectangle(double x0, double y0, double x1, double y1) {
  return {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
}

// compute_contact with centroids, equal-area diameters and the smaller area taken from
// polygon_properties (as the world does) unless r_a, r_b are given.
struct Body {
  Polygon vertices;
  PolygonProperties properties;
};

Body body(const Polygon& p) { return {p, polygon_properties(p, 1, 1)}; }

bool contact(const Body& a, const Body& b, double ra, double rb, Contact* out) {
  const double min_area = std::min(a.properties.area, b.properties.area);
  return compute_contact(a.vertices.data(), static_cast<int>(a.vertices.size()), a.properties.centroid, ra,
                         b.vertices.data(), static_cast<int>(b.vertices.size()), b.properties.centroid, rb, min_area,
                         kY, out);
}

void expect_vec_near(const Vec2& actual, const Vec2& expected, double tolerance, const char* what) {
  EXPECT_NEAR(actual.x(), expected.x(), tolerance) << what;
  EXPECT_NEAR(actual.y(), expected.y(), tolerance) << what;
}

TEST(Contact, TwoCrossings) {
  // A = [0,2]^2 (centroid (1,1)), B = [1,4]x[0.5,2.5] (centroid (2.5,1.5)). Overlap
  // [1,2]x[0.5,2]: A = 1.5, P1 = (2,0.5), P2 = (1,2) (test_clip.cpp). With r_i = 2, r_j = 3:
  // 1/L_c = (1/2 + 1/3)/2 = 5/12, F = Y * 1.5 * 5/12 = 0.625 Y. The contact line is
  // P2 - P1 = (-1, 1.5); its normal (1.5, 1)/sqrt(3.25) points from i to j (centre line
  // (1.5, 0.5)). Force point: midpoint of P1P2 = (1.5, 1.25). Stiffness Y |P1P2| / L_c.
  const Body a = body(rectangle(0, 0, 2, 2)), b = body(rectangle(1, 0.5, 4, 2.5));
  Contact c;
  ASSERT_TRUE(contact(a, b, 2.0, 3.0, &c));
  EXPECT_EQ(c.kind, ContactKind::kTwoCrossings);
  EXPECT_NEAR(c.area, 1.5, 1e-15);
  EXPECT_NEAR(c.force, 0.625 * kY, 1e-12 * kY);
  expect_vec_near(c.normal, Vec2(1.5, 1.0) / std::sqrt(3.25), 1e-15, "normal");
  expect_vec_near(c.point, Vec2(1.5, 1.25), 1e-15, "midpoint of P1P2");
  EXPECT_NEAR(c.stiffness, kY * std::sqrt(3.25) * 5.0 / 12.0, 1e-12 * kY);
  // Perpendicular to P1P2, pushing j away from i.
  EXPECT_NEAR(c.normal.dot(Vec2(-1, 1.5)), 0.0, 1e-15);
  EXPECT_GT(c.normal.dot(b.properties.centroid - a.properties.centroid), 0.0);
  EXPECT_NEAR(c.normal.norm(), 1.0, 1e-15);
}

TEST(Contact, TwoCrossingsAtAnAngle) {
  // A = [0,2]^2 (centroid (1,1)), B = triangle (1,1), (3,1.5), (1.5,3.5) (centroid (11/6, 2)).
  // Overlap (test_clip.cpp, TriangleOverACorner): area 31/40, centroid (237/155, 575/372),
  // P1 = (2,1.25), P2 = (1.2,2). Contact line P2 - P1 = (-0.8, 0.75): normal (0.75, 0.8) /
  // sqrt(1.2025), which is not the centre line (5/6, 1); force point (1.6, 1.625), which is not
  // the overlap centroid. r_i = 2, r_j = 3: F = Y (31/40)(5/12), stiffness Y sqrt(1.2025)(5/12).
  const Body a = body(rectangle(0, 0, 2, 2)), b = body({Vec2(1, 1), Vec2(3, 1.5), Vec2(1.5, 3.5)});
  Contact c;
  ASSERT_TRUE(contact(a, b, 2.0, 3.0, &c));
  EXPECT_EQ(c.kind, ContactKind::kTwoCrossings);
  EXPECT_NEAR(c.area, 0.775, 1e-15);
  EXPECT_NEAR(c.force, kY * 0.775 * 5.0 / 12.0, 1e-12 * kY);
  expect_vec_near(c.normal, Vec2(0.75, 0.8) / std::sqrt(1.2025), 1e-15, "normal");
  expect_vec_near(c.point, Vec2(1.6, 1.625), 1e-15, "midpoint of P1P2");
  EXPECT_NEAR(c.stiffness, kY * std::sqrt(1.2025) * 5.0 / 12.0, 1e-12 * kY);
  EXPECT_NEAR(c.normal.dot(Vec2(-0.8, 0.75)), 0.0, 1e-15);
}

TEST(Contact, TwoCrossingsIsAntisymmetric) {
  // Swapping i and j gives the same force at the same point with the opposite normal
  // (Newton's third law), though the clipper walks the other polygon's boundary.
  const Body a = body(rectangle(0, 0, 2, 2)), b = body(rectangle(1, 0.5, 4, 2.5));
  Contact ij, ji;
  ASSERT_TRUE(contact(a, b, 2.0, 3.0, &ij));
  ASSERT_TRUE(contact(b, a, 3.0, 2.0, &ji));
  EXPECT_EQ(ji.kind, ContactKind::kTwoCrossings);
  EXPECT_NEAR(ji.force, ij.force, 1e-12 * ij.force);
  expect_vec_near(ji.normal, -ij.normal, 1e-15, "opposite normal");
  expect_vec_near(ji.point, ij.point, 1e-15, "same point");
}

TEST(Contact, EqualAreaDiametersSetTheContactLength) {
  // The same overlap with the bodies' own r = 2 sqrt(A/pi): A_i = 4, A_j = 6, so
  // 1/L_c = (1/(2 sqrt(4/pi)) + 1/(2 sqrt(6/pi)))/2 and F = Y * 1.5 / L_c.
  const Body a = body(rectangle(0, 0, 2, 2)), b = body(rectangle(1, 0.5, 4, 2.5));
  const double ri = 2 * std::sqrt(4 / M_PI), rj = 2 * std::sqrt(6 / M_PI);
  Contact c;
  ASSERT_TRUE(contact(a, b, a.properties.equal_area_diameter, b.properties.equal_area_diameter, &c));
  EXPECT_NEAR(c.force, kY * 1.5 * 0.5 * (1 / ri + 1 / rj), 1e-12 * c.force);
}

TEST(Contact, ManyCrossings) {
  // A = [0,2]^2, B = trapezoid (-1,0.5), (3,0.25), (3,1.75), (-1,1.5) (test_clip.cpp): 4
  // crossings, overlap area 2.5 with centroid (31/30, 1), chord sum (0, 0.25). The normal is
  // perpendicular to the chord sum, i.e. along x; B's centroid is at x = -1 + 4 (1 + 2*1.5)/
  // (3 * 2.5) = 17/15 > 1 = A's, so it points to +x. Force at the overlap centroid,
  // F = Y * 2.5 / L_c with r_i = 2, r_j = 3 (1/L_c = 5/12); stiffness Y |chord sum| / L_c.
  const Body a = body(rectangle(0, 0, 2, 2));
  const Body b = body({Vec2(-1, 0.5), Vec2(3, 0.25), Vec2(3, 1.75), Vec2(-1, 1.5)});
  expect_vec_near(b.properties.centroid, Vec2(17.0 / 15.0, 1.0), 1e-14, "trapezoid centroid");
  Contact c;
  ASSERT_TRUE(contact(a, b, 2.0, 3.0, &c));
  EXPECT_EQ(c.kind, ContactKind::kManyCrossings);
  EXPECT_NEAR(c.area, 2.5, 1e-14);
  EXPECT_NEAR(c.force, kY * 2.5 * 5.0 / 12.0, 1e-12 * kY);
  expect_vec_near(c.normal, Vec2(1, 0), 1e-14, "normal perpendicular to the chord sum");
  expect_vec_near(c.point, Vec2(31.0 / 30.0, 1.0), 1e-14, "overlap centroid");
  EXPECT_NEAR(c.stiffness, kY * 0.25 * 5.0 / 12.0, 1e-12 * kY);
}

// Rigid motion of a polygon: rotation by phi about `about`, then translation by shift.
Polygon moved(const Polygon& p, const Vec2& shift, double phi, const Vec2& about) {
  Polygon out;
  for (const Vec2& v : p) {
    const Vec2 r = v - about;
    out.push_back(about + shift + Vec2(std::cos(phi) * r.x() - std::sin(phi) * r.y(),
                                       std::sin(phi) * r.x() + std::cos(phi) * r.y()));
  }
  return out;
}

TEST(Contact, ManyCrossingsActOnTheAreaGradientLine) {
  // An asymmetric four-crossing overlap: B = (-1,0.5), (3,0.2), (3,1.9), (-1,1.4) through
  // A = [0,2]^2. The force on B acts along the area's gradient line (docs/model.md#contacts):
  // with n = -dA/dx_B / |dA/dx_B|, cross(point - O, n) = -(dA/dphi_B about O) / |dA/dx_B|.
  // Reference: central differences of the exact overlap area (convex_overlap_area), step 1e-6,
  // whose truncation error is ~1e-12 relative here (the area is smooth in the motion while
  // the crossings stay on the same edges); 1e-7 leaves room for the differences' round-off.
  const Body a = body(rectangle(0, 0, 2, 2));
  const Polygon b_shape = {Vec2(-1, 0.5), Vec2(3, 0.2), Vec2(3, 1.9), Vec2(-1, 1.4)};
  const Body b = body(b_shape);
  for (const ContactLaw law : {ContactLaw::kPaper, ContactLaw::kPotential}) {
    Contact c;
    const double min_area = std::min(a.properties.area, b.properties.area);
    ASSERT_TRUE(compute_contact(a.vertices.data(), 4, a.properties.centroid, 2.0, b.vertices.data(), 4,
                                b.properties.centroid, 3.0, min_area, kY, &c, -1, law));
    EXPECT_EQ(c.kind, ContactKind::kManyCrossings);
    const Vec2 origin(0.3, -0.7);  // any point: the torque balance holds about every one
    const double h = 1e-6;
    auto area = [&](const Vec2& shift, double phi) {
      const Polygon q = moved(b_shape, shift, phi, origin);
      return convex_overlap_area(a.vertices.data(), 4, q.data(), 4);
    };
    const Vec2 d_dx((area(Vec2(h, 0), 0) - area(Vec2(-h, 0), 0)) / (2 * h),
                    (area(Vec2(0, h), 0) - area(Vec2(0, -h), 0)) / (2 * h));
    const double d_dphi = (area(Vec2::Zero(), h) - area(Vec2::Zero(), -h)) / (2 * h);
    const Vec2 n = -d_dx / d_dx.norm();
    expect_vec_near(c.normal, n, 1e-7, "normal along minus the area gradient");
    EXPECT_NEAR(cross(c.point - origin, n), -d_dphi / d_dx.norm(), 1e-7) << "force on the gradient line";
    // The line is not through the overlap centroid here (the old rule's point): 0.02 cm off.
    ConvexOverlap overlap;
    ASSERT_TRUE(convex_overlap(a.vertices.data(), 4, b.vertices.data(), 4, &overlap));
    EXPECT_GT(std::abs(cross(overlap.centroid - c.point, n)), 1e-3);
  }
}

TEST(Contact, ContainedUsesTheCentreLine) {
  // B = [1,2]x[1,3] (centroid (1.5,2)) inside A = [0,4]^2 (centroid (2,2)): no crossing.
  // Normal along the centre line i -> j: (-1, 0); point: the overlap (= B) centroid (1.5, 2);
  // F = Y * 2 / L_c with r_i = 2, r_j = 3.
  const Body a = body(rectangle(0, 0, 4, 4)), b = body(rectangle(1, 1, 2, 3));
  Contact c;
  ASSERT_TRUE(contact(a, b, 2.0, 3.0, &c));
  EXPECT_EQ(c.kind, ContactKind::kContained);
  EXPECT_NEAR(c.area, 2.0, 1e-15);
  EXPECT_NEAR(c.force, kY * 2.0 * 5.0 / 12.0, 1e-12 * kY);
  expect_vec_near(c.normal, Vec2(-1, 0), 1e-15, "centre line");
  expect_vec_near(c.point, Vec2(1.5, 2.0), 1e-15, "overlap centroid");

  // The other order (small one first): normal (1, 0), same point and force.
  Contact r;
  ASSERT_TRUE(contact(b, a, 3.0, 2.0, &r));
  EXPECT_EQ(r.kind, ContactKind::kContained);
  expect_vec_near(r.normal, Vec2(1, 0), 1e-15, "centre line, swapped");
  expect_vec_near(r.point, Vec2(1.5, 2.0), 1e-15, "overlap centroid, swapped");
  EXPECT_NEAR(r.force, c.force, 1e-12 * c.force);
}

TEST(Contact, TouchingNeighboursGiveNoContact) {
  // A whole shared side (the intact solid's initial state) and a slanted shared side.
  Contact c;
  EXPECT_FALSE(contact(body(rectangle(0, 0, 1, 1)), body(rectangle(1, 0, 2, 1)), 1.0, 1.0, &c));
  EXPECT_EQ(c.kind, ContactKind::kNone);
  EXPECT_EQ(c.force, 0.0);
  EXPECT_EQ(c.area, 0.0);
  const Body left = body({Vec2(0, 0), Vec2(1.3, 0.1), Vec2(0.7, 1.9)});
  const Body right = body({Vec2(1.3, 0.1), Vec2(2.5, 1.2), Vec2(0.7, 1.9)});
  EXPECT_FALSE(contact(left, right, 1.0, 1.0, &c));
  EXPECT_FALSE(contact(right, left, 1.0, 1.0, &c));
  EXPECT_EQ(c.force, 0.0);
  EXPECT_TRUE(c.normal.allFinite());
}

TEST(Contact, SliverThresholdIsRelativeToTheSmallerArea) {
  // [0,1]^2 against [1-e,2]x[0,1]: overlap 1 x e. Below kTouchingAreaFraction * min_area
  // (1e-10 * 1) it counts as touching; above, it is a contact with F = Y e / L_c (r = 1, 1) whose
  // normal, perpendicular to the sliver's long side, is +x.
  const Body a = body(rectangle(0, 0, 1, 1));
  Contact c;
  EXPECT_FALSE(contact(a, body(rectangle(1 - 1e-12, 0, 2, 1)), 1.0, 1.0, &c)) << "area 1e-12";
  const double e = 1.0 - (1.0 - 1e-8);  // the sliver width as represented
  ASSERT_TRUE(contact(a, body(rectangle(1 - 1e-8, 0, 2, 1)), 1.0, 1.0, &c)) << "area 1e-8";
  EXPECT_EQ(c.kind, ContactKind::kTwoCrossings);
  EXPECT_NEAR(c.force, kY * e, 1e-6 * kY * e);
  expect_vec_near(c.normal, Vec2(1, 0), 1e-12, "normal");
}

// --- The potential law (ContactLaw::kPotential) and why the paper's law is not one. ---

// A rigid motion of a polygon: rotate by dphi about its centroid c, then translate by (dx, dy).
Polygon moved(const Polygon& p, const Vec2& c, double dx, double dy, double dphi) {
  Polygon out;
  const double cs = std::cos(dphi), sn = std::sin(dphi);
  for (const Vec2& v : p) {
    const Vec2 r = v - c;
    out.emplace_back(c.x() + cs * r.x() - sn * r.y() + dx, c.y() + sn * r.x() + cs * r.y() + dy);
  }
  return out;
}

// The generalised force (Fx_a, Fy_a, M_a, Fx_b, Fy_b, M_b) of a contact, torques about each
// polygon's own centroid.
std::array<double, 6> generalised_force(const Polygon& a, const Vec2& ca, const Polygon& b, const Vec2& cb, double r,
                                        ContactLaw law) {
  Contact c;
  const double min_area = std::min(polygon_properties(a, 1, 1).area, polygon_properties(b, 1, 1).area);
  if (!compute_contact(a.data(), static_cast<int>(a.size()), ca, r, b.data(), static_cast<int>(b.size()), cb, r,
                       min_area, kY, &c, -1, law))
    return {0, 0, 0, 0, 0, 0};
  const Vec2 fb = c.force * c.normal;
  return {-fb.x(), -fb.y(), -cross(c.point - ca, fb), fb.x(), fb.y(), cross(c.point - cb, fb)};
}

// Random convex polygon: n points on an ellipse at sorted random angles, around `centre`.
Polygon random_convex(std::mt19937_64& rng, const Vec2& centre, double radius) {
  std::uniform_real_distribution<double> u(0, 1);
  const int n = 4 + static_cast<int>(u(rng) * 5);
  std::vector<double> angle(n);
  for (double& t : angle) t = 2 * M_PI * u(rng);
  std::sort(angle.begin(), angle.end());
  const double ax = radius * (0.7 + 0.6 * u(rng)), ay = radius * (0.7 + 0.6 * u(rng));
  Polygon p;
  for (double t : angle) p.emplace_back(centre.x() + ax * std::cos(t), centre.y() + ay * std::sin(t));
  return p;
}

// The potential law is the exact negative gradient of V = Y A^2 / (2 L_c h), h = kHexagonSide
// L_c for polygons that are not neighbours (shared_side = 0): central differences of V (A from
// the clipper) against the returned forces and torques, on 200 random overlapping pairs (two
// crossings) and 40 pairs of squares turned ~45 degrees against each other (eight crossings).
// Measured worst 7e-9 of the largest component; tolerance 1e-7: central differences at step
// 1e-6 cm on centimetre polygons are accurate to ~1e-10, and a vertex crossing an edge inside
// the stencil makes A only piecewise smooth.
TEST(ContactPotential, ForcesAreTheExactGradientOfTheEnergy) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const double r = 1.0;  // equal-area diameter of both (sets L_c = 1)
  const double k = kY / (r * kHexagonSide * r);
  // Largest relative error over the six components; NaN if any is not finite.
  auto gradient_error = [&](const Polygon& a, const Polygon& b) {
    const Vec2 ca = polygon_properties(a, 1, 1).centroid, cb = polygon_properties(b, 1, 1).centroid;
    const auto force = generalised_force(a, ca, b, cb, r, ContactLaw::kPotential);
    const double h = 1e-6;
    std::array<double, 6> numeric{};
    for (int q = 0; q < 6; ++q) {
      double energy[2];
      for (int side = 0; side < 2; ++side) {
        const double s = side == 0 ? h : -h;
        const double d[3] = {q % 3 == 0 ? s : 0, q % 3 == 1 ? s : 0, q % 3 == 2 ? s : 0};
        const Polygon pa = q < 3 ? moved(a, ca, d[0], d[1], d[2]) : a;
        const Polygon pb = q >= 3 ? moved(b, cb, d[0], d[1], d[2]) : b;
        const double area =
            convex_overlap_area(pa.data(), static_cast<int>(pa.size()), pb.data(), static_cast<int>(pb.size()));
        energy[side] = 0.5 * k * area * area;
      }
      numeric[q] = -(energy[0] - energy[1]) / (2 * h);
    }
    double scale = 0, error = 0;
    for (int q = 0; q < 6; ++q) scale = std::max(scale, std::abs(numeric[q]));
    for (int q = 0; q < 6; ++q) {
      const double e = std::abs(force[q] - numeric[q]) / scale;
      if (!(e <= error)) error = e;  // keeps a NaN
    }
    return scale > 0 ? error : NAN;
  };
  int tested = 0, many = 0;
  double worst = 0;
  for (int trial = 0; tested < 200 && trial < 2000; ++trial) {
    const Polygon a = random_convex(rng, Vec2(0, 0), 0.5);
    const Polygon b = random_convex(rng, Vec2(0.8 + 0.1 * u(rng), 0.3 * u(rng)), 0.5);
    ConvexOverlap overlap;
    if (!convex_overlap(a.data(), static_cast<int>(a.size()), b.data(), static_cast<int>(b.size()), &overlap) ||
        overlap.crossing_count < 2 || overlap.area < 1e-4)
      continue;
    const double e = gradient_error(a, b);
    if (!(e <= worst)) worst = e;
    ++tested;
  }
  const Polygon square = rectangle(-0.5, -0.5, 0.5, 0.5);
  for (int trial = 0; trial < 40; ++trial) {
    const Polygon a = moved(square, Vec2(0, 0), 0, 0, 0.2 * u(rng));
    const Polygon b = moved(square, Vec2(0, 0), 0.05 * u(rng), 0.05 * u(rng), M_PI / 4 + 0.05 * u(rng));
    ConvexOverlap overlap;
    ASSERT_TRUE(convex_overlap(a.data(), 4, b.data(), 4, &overlap));
    many += overlap.crossing_count > 2;
    const double e = gradient_error(a, b);
    if (!(e <= worst)) worst = e;
  }
  std::printf(
      "[ contact ] potential law vs central differences of V, %d + 40 pairs (%d with > 2 crossings): worst %.2g\n",
      tested, many, worst);
  EXPECT_EQ(tested, 200);
  EXPECT_GE(many, 30);
  EXPECT_LT(worst, 1e-7);  // also fails on NaN
}

// Work done by the contact on b while b goes once around a closed loop in (x, phi) against a
// fixed a (a square), by the midpoint rule over 4000 steps. A potential force does none, up to
// the quadrature (~1e-6 of the work on one leg); the paper's law does.
double loop_work(ContactLaw law, double* leg_work) {
  const Polygon a = rectangle(-1, -0.5, 0, 0.5);
  const Polygon b0 = rectangle(0, -0.5, 1, 0.5);
  const Vec2 ca(-0.5, 0), cb(0.5, 0);
  const double r = 1.0;
  const int steps = 4000;
  // Loop: x from overlap 0.02 to 0.06 cm and back, phi from 0 to 0.04 rad and back, as an ellipse.
  auto config = [](double t) { return std::array<double, 2>{-0.04 - 0.02 * std::cos(t), 0.02 + 0.02 * std::sin(t)}; };
  double work = 0, leg = 0;
  for (int s = 0; s < steps; ++s) {
    const double t0 = 2 * M_PI * s / steps, t1 = 2 * M_PI * (s + 1) / steps, tm = 0.5 * (t0 + t1);
    const auto q0 = config(t0), q1 = config(t1), qm = config(tm);
    const Polygon b = moved(b0, cb, qm[0], 0, qm[1]);
    const auto f = generalised_force(a, ca, b, Vec2(cb.x() + qm[0], cb.y()), r, law);
    const double dw = f[3] * (q1[0] - q0[0]) + f[5] * (q1[1] - q0[1]);
    work += dw;
    if (s < steps / 2) leg += dw;
  }
  *leg_work = std::abs(leg);
  return work;
}

TEST(ContactPotential, NoWorkAroundAClosedLoop) {
  double leg = 0;
  const double work = loop_work(ContactLaw::kPotential, &leg);
  std::printf("[ contact ] potential law: work around the loop %.3g erg, one leg %.4g erg\n", work, leg);
  EXPECT_GT(leg, 0);
  EXPECT_LT(std::abs(work), 1e-5 * leg) << "work " << work << " erg, one leg " << leg << " erg";
}

// The paper's force Y A / L_c along the contact line's normal, at its midpoint, is not the
// gradient of any function: the same loop gives work of the order of a percent of a leg's. This
// is the measured reason a vibrating solid gains energy under that law (docs/model.md#contact-law).
TEST(ContactPotential, ThePapersLawDoesWorkAroundAClosedLoop) {
  double leg = 0;
  const double work = loop_work(ContactLaw::kPaper, &leg);
  std::printf("[ contact ] paper law: work around the loop %.4g erg, one leg %.4g erg (ratio %.3g)\n", work, leg,
              work / leg);
  EXPECT_GT(std::abs(work), 1e-3 * leg);
}

// Face-to-face contact of two unit squares pressed together by d: the potential law's force is
// Y A |P1P2| / (L_c h) = Y d / (L_c h) with A = d and |P1P2| = 1, at the centre of the shared
// side by symmetry; the paper's is Y d / L_c. As neighbours (shared side 1 = h) the two agree
// exactly; as strangers h = kHexagonSide L_c. A shared side shorter than that does not lower h.
TEST(ContactPotential, FaceContactMagnitudeAndPoint) {
  const double d = 0.01;
  const Body a = body(rectangle(-1, -0.5, 0, 0.5));
  const Body b = body(rectangle(-d, -0.5, 1 - d, 0.5));
  Contact c, paper;
  ASSERT_TRUE(compute_contact(a.vertices.data(), 4, a.properties.centroid, 1.0, b.vertices.data(), 4,
                              b.properties.centroid, 1.0, 1.0, kY, &paper));
  ASSERT_TRUE(compute_contact(a.vertices.data(), 4, a.properties.centroid, 1.0, b.vertices.data(), 4,
                              b.properties.centroid, 1.0, 1.0, kY, &c, -1, ContactLaw::kPotential, 1.0));
  EXPECT_NEAR(c.force, paper.force, 1e-9 * paper.force);
  EXPECT_NEAR(c.force, kY * d, 1e-9 * c.force);
  expect_vec_near(c.normal, Vec2(1, 0), 1e-12, "normal");
  EXPECT_NEAR(c.point.y(), 0.0, 1e-12);
  ASSERT_TRUE(compute_contact(a.vertices.data(), 4, a.properties.centroid, 1.0, b.vertices.data(), 4,
                              b.properties.centroid, 1.0, 1.0, kY, &c, -1, ContactLaw::kPotential, 0.0));
  EXPECT_NEAR(c.force, kY * d / kHexagonSide, 1e-9 * c.force);
  ASSERT_TRUE(compute_contact(a.vertices.data(), 4, a.properties.centroid, 1.0, b.vertices.data(), 4,
                              b.properties.centroid, 1.0, 1.0, kY, &c, -1, ContactLaw::kPotential, 0.1));
  EXPECT_NEAR(c.force, kY * d / kHexagonSide, 1e-9 * c.force);
  // Contained: the area does not change with small motions, so the law falls back to the paper's.
  const Body big = body(rectangle(-2, -2, 2, 2));
  const Body small = body(rectangle(-0.5, -0.25, 0.5, 0.25));
  ASSERT_TRUE(compute_contact(big.vertices.data(), 4, big.properties.centroid, 4.5, small.vertices.data(), 4,
                              small.properties.centroid, 0.8, 0.5, kY, &c, -1, ContactLaw::kPotential));
  EXPECT_EQ(c.kind, ContactKind::kContained);
  EXPECT_NEAR(c.force, kY * 0.5 * 0.5 * (1 / 4.5 + 1 / 0.8), 1e-6 * c.force);
}

}  // namespace
}  // namespace fragsim
