// SPDX-License-Identifier: GPL-3.0-or-later
// Tests of app/check_contacts.h: our convex-pair contact (sim/contact.h) against Box2D 2.4.1,
// on a few thousand random pairs and a compressed lattice, and two-polygon collisions in both
// engines. The bounds themselves are derived in app/check_contacts.cpp; here: that they hold, that
// the figures docs/validation.md#box2d quotes stay where they are, and that a broken normal is caught.
#include "app/crosscheck/check_contacts.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fragsim {
namespace {

constexpr double kDeg = M_PI / 180;

StaticCheckOptions small_options() {
  StaticCheckOptions options;
  options.random_pairs = 3000;
  options.seed = 7;
  options.lattice_diameter = 16;  // cm: ~180 polygons, ~500 neighbour pairs
  return options;
}

const StaticCheckReport& unmodified_report() {
  static const StaticCheckReport report = run_static_check(small_options());
  return report;
}

TEST(CheckContacts, StaticAgreesWithBox2d) {
  const StaticCheckReport& r = unmodified_report();
  print_static_report(stdout, r, false);
  EXPECT_TRUE(r.passed());
  for (const std::string& v : r.violations) ADD_FAILURE() << v;
  // Enough of every kind was compared.
  EXPECT_GT(r.both_overlap, 1000);
  EXPECT_GT(r.both_clear, 300);
  EXPECT_GT(r.small_one_point, 500);
  EXPECT_GT(r.lattice_neighbours, 300);
  EXPECT_GT(r.face_contacts, 500);
  // Overlap yes/no: only Box2D's own misses (its b2Distance says overlap), at most 1e-3.
  EXPECT_EQ(r.disagree, r.box2d_missed);
  EXPECT_GE(r.agreement, 0.999);
  // A vertex into a face: the overlap is a triangle on the face, the normals agree to float
  // rounding (measured median 5e-7 deg), and A/|P1P2| is half Box2D's depth (a triangle's mean).
  EXPECT_LT(r.angle_one_point.median, 1e-4 * kDeg);
  EXPECT_NEAR(r.depth_ratio_one_point.median, 0.5, 1e-4);
  // Lattice neighbours at 1 % compression: the chord runs corner to corner of a sliver of depth
  // ~0.01 l0, so the normals differ by ~ depth/side (measured median 0.3 deg); the mean depth
  // A/|P1P2| is Box2D's within ~0.1 % (median).
  EXPECT_LT(r.angle_lattice.median, 1.0 * kDeg);
  EXPECT_LT(r.depth_error_lattice.median, 0.005);
  // Our force point on Box2D's contact segment for every thin face contact.
  EXPECT_EQ(r.point_inside, r.face_contacts);
}

// Acceptance of the cross-check issue: a sign error in our normal is caught.
TEST(CheckContacts, FlippedNormalIsCaught) {
  StaticCheckOptions options = small_options();
  options.hook = [](Contact* c) { c->normal = -c->normal; };
  const StaticCheckReport r = run_static_check(options);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.opposite_normals_thin, r.thin);  // every thin overlap now points the wrong way
  for (const std::string& v : r.violations) std::printf("  (expected) %s\n", v.c_str());
}

// A normal along the contact line instead of across it breaks the slab bound.
TEST(CheckContacts, NormalAlongTheChordIsCaught) {
  StaticCheckOptions options = small_options();
  options.hook = [](Contact* c) { c->normal = perp(c->normal); };
  const StaticCheckReport r = run_static_check(options);
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.angle_over_bound, r.thin / 2);
}

// A force point off the contact line (moved by 0.1, a tenth of a polygon, along x) is caught.
TEST(CheckContacts, MisplacedForcePointIsCaught) {
  StaticCheckOptions options = small_options();
  options.hook = [](Contact* c) { c->point += Vec2(0.1, 0); };
  const StaticCheckReport r = run_static_check(options);
  EXPECT_FALSE(r.passed());
  EXPECT_GT(r.point_outside, r.face_contacts / 2);
}

TEST(CheckContacts, DynamicAgreesWithBox2d) {
  const DynamicCheckReport r = run_dynamic_check();
  print_dynamic_report(stdout, r);
  EXPECT_TRUE(r.passed());
  for (const std::string& v : r.violations) ADD_FAILURE() << v;
  ASSERT_EQ(r.collisions.size(), 6u);
  for (const CollisionComparison& c : r.collisions) {
    SCOPED_TRACE(c.name + " at " + std::to_string(c.speed) + " cm/s");
    // Head-on, nothing turns: our overlap spring is linear in the depth (A = S * depth) and
    // conservative, so the bounce is elastic up to the Gear integration error (measured 3e-6).
    if (c.name == "head-on") {
      EXPECT_NEAR(c.restitution, 1.0, 1e-4);
      EXPECT_NEAR(c.ours_energy_ratio, 1.0, 1e-4);
    }
    // Box2D with that restitution keeps the kinetic energy; ours may gain or lose some where the
    // polygons turn (docs/model.md#contact-law): within 1 % here.
    EXPECT_NEAR(c.box2d_energy_ratio, c.restitution * c.restitution, 1e-4);
    EXPECT_NEAR(c.ours_energy_ratio, 1.0, 0.01);
  }
}

// ---------------------------------------------------------------- the plate

PlateCheckOptions small_plate_options() {
  PlateCheckOptions options;
  options.random_polygons = 3000;
  options.seed = 7;
  options.lattice_diameter = 16;  // cm: ~180 cells
  return options;
}

const PlateCheckReport& unmodified_plate_report() {
  static const PlateCheckReport report = run_plate_check(small_plate_options());
  return report;
}

// Polygons on a plate against b2CollidePolygons with a 16 x 8 box whose top face is the plate's
// surface (bounds derived in app/crosscheck/check_contacts.cpp, plate check).
TEST(CheckContactsPlate, StaticAgreesWithBox2d) {
  const PlateCheckReport& r = unmodified_plate_report();
  print_plate_report(stdout, r, false);
  EXPECT_TRUE(r.passed());
  for (const std::string& v : r.violations) ADD_FAILURE() << v;
  // Enough of every kind: the placement mixture puts ~50 % at small depths, ~25 % deeper.
  EXPECT_GT(r.both_contact, 1500);
  EXPECT_GT(r.both_clear, 300);
  EXPECT_GT(r.one_point, 500);
  EXPECT_GT(r.two_points, 300);
  EXPECT_GT(r.face_contacts, 50);
  EXPECT_GT(r.contained, 30);
  // Contact yes/no agrees outside the borderline band, with no exception (no corners in play).
  EXPECT_EQ(r.disagree, 0);
  // Away from the box's corners Box2D's reference face is always the box's top face.
  EXPECT_EQ(r.reference_on_polygon, 0);
  // Depths and points agree to Box2D's float rounding at ~5 units (~5e-7; measured max 3e-7).
  EXPECT_LT(r.depth_difference.max, 1e-6);
  EXPECT_LT(r.vertex_error.max, 1e-6);
  EXPECT_EQ(r.point_inside, r.face_contacts);
}

// A flipped plate normal is caught on every contact.
TEST(CheckContactsPlate, FlippedNormalIsCaught) {
  PlateCheckOptions options = small_plate_options();
  options.hook = [](Contact* c) { c->normal = -c->normal; };
  const PlateCheckReport r = run_plate_check(options);
  EXPECT_FALSE(r.passed());
  EXPECT_EQ(r.angle_over, r.both_contact);
  for (const std::string& v : r.violations) std::printf("  (expected) %s\n", v.c_str());
}

// A force point moved by 0.1 (a tenth of a polygon) along x, or by 1e-3 along the normal (off the
// surface), is caught: off the midpoint of Box2D's chord, and (for the second) off its face.
TEST(CheckContactsPlate, MisplacedForcePointIsCaught) {
  PlateCheckOptions options = small_plate_options();
  options.hook = [](Contact* c) { c->point += Vec2(0.1, 0); };
  const PlateCheckReport along = run_plate_check(options);
  EXPECT_FALSE(along.passed());
  const int two_crossings = along.both_contact - along.contained;
  EXPECT_EQ(along.chord_over, two_crossings);
  options.hook = [](Contact* c) { c->point += 1e-3 * c->normal; };
  const PlateCheckReport off = run_plate_check(options);
  EXPECT_FALSE(off.passed());
  EXPECT_EQ(off.point_off_face, two_crossings);
  // The chord's allowance grows as 1/sin(angle of the crossed edge to the surface): a nearly
  // parallel edge may allow 1e-3.
  EXPECT_GT(off.chord_over, 0.99 * two_crossings);
}

// A polygon dropped on the plate (our World) and on a static box (b2World), friction 0: same
// rebound direction within the pairs' tolerance, tangential velocity kept by both.
TEST(CheckContactsPlate, DynamicAgreesWithBox2d) {
  const PlateDynamicReport r = run_plate_dynamic_check();
  print_plate_dynamic_report(stdout, r);
  EXPECT_TRUE(r.passed());
  for (const std::string& v : r.violations) ADD_FAILURE() << v;
  ASSERT_EQ(r.drops.size(), 6u);
  for (const DropComparison& d : r.drops) {
    SCOPED_TRACE(d.name + " at " + std::to_string(d.speed) + " cm/s");
    // A flat face on the plate: the chord's midpoint does not move with the depth, so the paper's
    // law is a linear spring along the normal and the rebound elastic up to the Gear scheme's
    // error (as the pairs' head-on case: measured 1.000002).
    EXPECT_NEAR(d.restitution, 1.0, 1e-4);
    EXPECT_LT(d.ours_tangential_change, 1e-12);
    EXPECT_LT(d.box2d_tangential_change, 1e-5);
  }
}

}  // namespace
}  // namespace fragsim
