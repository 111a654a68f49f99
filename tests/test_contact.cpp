// Tests of sim/contact.h: the overlap repulsion of MODEL.md section 3 (paper eq. 2),
// F = Y A / L_c with 1/L_c = (1/r_i + 1/r_j)/2, for each of the three geometric cases
// (two crossings, more than two, containment) and for touching neighbours. The overlap
// geometry of each configuration is worked out by hand in test_clip.cpp; the numbers below
// follow from it.
#include "sim/contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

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
                         b.vertices.data(), static_cast<int>(b.vertices.size()), b.properties.centroid, rb,
                         min_area, kY, out);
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

}  // namespace
}  // namespace fragsim
