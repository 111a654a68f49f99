// SPDX-License-Identifier: GPL-3.0-or-later
// `fragsim check-contacts`: cross-check of our convex-pair contact (sim/contact.h,
// docs/model.md#contacts) against Box2D 2.4.1, statically (b2CollidePolygons on the same polygons) and
// dynamically (two unbonded polygons colliding in our World and in a b2World); and of the plate's
// contact (sim/plate.h) against a polygon on a large static box whose top face is the plate's
// surface, statically and dynamically (a polygon dropped on the plate / on the box).
// The comparison lives in app/check_contacts.cpp, which tests/test_check_contacts.cpp also
// compiles; the CLI only prints the reports.
#pragma once

#include <cstdint>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "sim/contact.h"
#include "sim/plate.h"
#include "sim/vec2.h"

namespace fragsim {

struct CheckContactsArgs {
  int pairs = 10000;               // --pairs N random convex pairs
  uint64_t seed = 1;               // --seed S
  bool verbose = false;            // --verbose: print the worst cases in full
  double lattice_diameter = 30.0;  // cm, disc lattice compressed for the neighbour pairs
  double compression = 0.01;       // fraction by which the lattice's centroids are pulled in
  bool dynamic = true;             // also run the collisions in both engines
  int plate_polygons = 10000;      // random convex polygons placed on the plate
};

// Post-processes our contact before it is compared; empty in the product. The negative test
// passes one that flips the normal and expects the check to fail.
using ContactHook = std::function<void(Contact*)>;

// ---------------------------------------------------------------- static check

// One compared pair. Lengths in Box2D units (the lattice cell, or ~1 for random pairs).
struct PairComparison {
  enum class Source { kRandom, kLattice } source = Source::kRandom;
  int index = 0, index_b = -1;  // random pair number; lattice: polygons i and j
  bool shared_side = false;     // lattice neighbours (a beam in the model)
  std::vector<Vec2> a, b;       // CCW vertices exactly as Box2D got them (float values)
  // Ours.
  bool ours_overlap = false;
  Contact contact;  // after the hook
  int crossings = 0;
  double chord_length = 0;  // |P1P2|
  double ours_depth = 0;    // A / |P1P2| (two crossings), else sqrt(A); 0: no overlap
  // Box2D.
  int box2d_points = 0;              // manifold points with separation <= 0
  bool box2d_face_a = true;          // reference face on a (else on b)
  Vec2 box2d_normal = Vec2::Zero();  // unit, from a to b
  Vec2 box2d_point[2] = {Vec2::Zero(), Vec2::Zero()};
  double box2d_separation[2] = {0, 0};
  double box2d_depth = 0;  // -(deepest separation) if points, else -distance
  double slab_depth = 0;   // depth of the incident polygon below the reference face
  // Derived.
  bool borderline = false;
  bool agree = false;
  bool small = false;               // small two-crossing overlap, compared in detail
  bool thin = false;                // small, and the slab depth <= 1/4 of |P1P2|
  bool box2d_missed = false;        // Box2D: no manifold, though b2Distance reports overlap
  double angle = 0;                 // rad, between our normal and Box2D's
  double angle_bound = 0;           // rad, asin(slab_depth / |P1P2|) + tolerance (pi: none)
  double line_angle = 0;            // rad, min(angle, pi - angle): between the normals' lines
  double depth_expected = 0;        // Box2D's mean depth over our contact line (see .cpp)
  double depth_error = 0;           // ours_depth / depth_expected - 1
  double depth_ratio = 0;           // ours_depth / box2d_depth
  double segment_length = 0;        // Box2D's contact segment along its face (0: one point)
  bool face_contact = false;        // thin, two Box2D points spanning >= half of |P1P2|
  double point_offset = 0;          // face contacts: our force point off the segment's line
  double point_overshoot = 0;       // face contacts: how far beyond the segment's ends
  bool point_inside = false;        // face contacts: on the segment within tolerance
  double point_tangent_offset = 0;  // vertex contacts: |our point - Box2D's| along the face / |P1P2|
  double box2d_point_distance = 0;  // largest distance of a Box2D point from our overlap polygon
};

struct Distribution {
  int count = 0;
  double median = 0, p95 = 0, max = 0;
};

struct StaticCheckReport {
  // Inputs.
  int random_pairs = 0, lattice_polygons = 0, lattice_candidate_pairs = 0;
  int skipped_polygons_over_8 = 0;  // lattice polygons Box2D cannot take (> 8 vertices)
  int skipped_polygons_welded = 0;  // changed by Box2D's welding or hull
  int skipped_pairs = 0;            // pairs with a skipped polygon
  // Overlap yes/no.
  int compared = 0, both_overlap = 0, both_clear = 0, borderline = 0, disagree = 0;
  int box2d_missed = 0;  // of disagree: Box2D's manifold misses an overlap (see .cpp)
  double agreement = 0;  // (compared - borderline - disagree) / (compared - borderline)
  // Small overlaps (two crossings, Box2D depth <= 5 % of the smaller diameter).
  int small = 0, small_one_point = 0, small_two_points = 0, thin = 0, lattice_neighbours = 0;
  Distribution angle_all, angle_one_point, angle_two_points, angle_lattice;  // rad
  Distribution angle_to_bound;                                 // undirected angle / slab bound, where there is a bound
  Distribution depth_ratio_one_point, depth_ratio_two_points;  // A/|P1P2| / Box2D's deepest
  Distribution depth_error_thin, depth_error_lattice;          // |A/|P1P2| / expected - 1|
  int face_contacts = 0, point_inside = 0;                     // our force point on Box2D's segment
  Distribution point_overshoot;                                // face contacts: beyond the segment / slab depth
  Distribution point_tangent_offset;                           // vertex contacts: along the face / |P1P2|
  // Over the bounds.
  int angle_over_bound = 0, opposite_normals_thin = 0, depth_lattice_over_bound = 0, point_outside = 0,
      box2d_point_off_overlap = 0;
  int large = 0, opposite_normals_large = 0;  // large overlaps: normals more than 90 deg apart
  std::vector<PairComparison> worst;          // worst cases (a few of each kind)
  std::vector<std::string> violations;        // broken bounds, in words
  bool passed() const { return violations.empty(); }
};

struct StaticCheckOptions {
  int random_pairs = 10000;
  uint64_t seed = 1;
  double lattice_diameter = 30.0;  // cm; 0: no lattice pairs
  double compression = 0.01;
  ContactHook hook;
};

StaticCheckReport run_static_check(const StaticCheckOptions& options);
void print_static_report(std::FILE* out, const StaticCheckReport& report, bool verbose);

// ---------------------------------------------------------------- dynamic check

struct CollisionComparison {
  std::string name;
  double speed = 0;  // cm/s of polygon 1 before the collision
  // Post-collision velocities (cm/s, rad/s) of polygon 0 (at rest before) and 1 (moving).
  Vec2 ours_velocity[2], box2d_velocity[2];
  double ours_spin[2] = {0, 0}, box2d_spin[2] = {0, 0};
  double direction_angle[2] = {0, 0};                    // rad, between the engines' post-collision velocities
  double angle_tolerance = 0;                            // rad
  double ours_energy_ratio = 0, box2d_energy_ratio = 0;  // kinetic energy after / before
  double restitution = 0;                                // Box2D's, set to ours measured head-on at this speed
  double contact_time = 0;                               // s, how long our overlap lasted
  bool ours_separated = false, box2d_separated = false;
};

struct DynamicCheckReport {
  std::vector<CollisionComparison> collisions;
  std::vector<std::string> violations;
  bool passed() const { return violations.empty(); }
};

DynamicCheckReport run_dynamic_check();
void print_dynamic_report(std::FILE* out, const DynamicCheckReport& report);

// ---------------------------------------------------------------- plate check

// One polygon on the plate. Lengths in Box2D units (the lattice cell, or ~1 for random polygons).
// Box2D sees the plate as a static box (16 x 8 units) whose top face, centred on the body's
// origin, is the plate's surface; the polygon lies within 4 units of the face's centre.
struct PlateComparison {
  enum class Source { kRandom, kLattice } source = Source::kRandom;
  int index = 0;              // random polygon number, or lattice polygon id
  std::vector<Vec2> polygon;  // CCW vertices exactly as Box2D got them (float values)
  Plate plate;                // ours: the box's top face as Box2D holds it (float position and rotation)
  // Ours.
  bool ours_contact = false;
  Contact contact;                                  // after the hook
  int crossings = 0;                                // of the polygon's boundary with the surface
  Vec2 crossing[2] = {Vec2::Zero(), Vec2::Zero()};  // P1, P2
  int submerged = 0;                                // vertices below the surface
  double chord_length = 0;                          // |P1P2|
  double ours_depth = 0;                            // deepest vertex below the surface (negative: gap)
  double ours_mean_depth = 0;                       // A / |P1P2|
  // Box2D.
  int box2d_points = 0;              // manifold points (separation <= 0)
  bool box2d_face_box = true;        // reference face on the box (else on the polygon)
  Vec2 box2d_normal = Vec2::Zero();  // unit, from the box to the polygon
  Vec2 box2d_point[2] = {Vec2::Zero(), Vec2::Zero()};
  double box2d_separation[2] = {0, 0};
  double box2d_depth = 0;    // -(deepest separation) if points, else -distance (b2Distance)
  bool box2d_chord = false;  // rays along the surface from either side hit the polygon
  Vec2 box2d_chord_end[2] = {Vec2::Zero(), Vec2::Zero()};  // where they enter it
  // Derived.
  bool borderline = false, agree = false;
  double angle = 0;                   // rad, between our normal and Box2D's
  double depth_difference = 0;        // |ours_depth - box2d_depth|
  double vertex_error = 0;            // Box2D's incident points against our submerged vertices
  bool count_mismatch = false;        // Box2D reports more points than vertices are submerged
  bool box2d_dropped_vertex = false;  // Box2D keeps one of >= 2 submerged vertices
  double point_height = 0;            // two crossings: |our point's distance from Box2D's face line|
  double chord_error = 0;             // |our point - midpoint of Box2D's chord| / its allowance
  double half_depth_error = 0;        // one vertex submerged: |A/|P1P2| - Box2D's depth / 2|
  bool thin = false;                  // two crossings, depth <= |P1P2| / 4
  bool face_contact = false;          // thin, two Box2D points spanning >= half of |P1P2|
  double segment_length = 0;          // of Box2D's two points along the face
  double point_overshoot = 0;         // face contacts: our point beyond Box2D's segment
  bool point_inside = false;          // face contacts: within the allowance
  double point_tangent_offset = 0;    // one Box2D point: |our point - Box2D's| along the face / |P1P2|
};

struct PlateCheckReport {
  int random_polygons = 0, lattice_polygons = 0, skipped = 0;  // skipped: Box2D cannot take it
  int compared = 0, both_contact = 0, both_clear = 0, borderline = 0, disagree = 0;
  int reference_on_polygon = 0;  // Box2D chose the polygon's face as reference
  int one_point = 0, two_points = 0, contained = 0, thin = 0, face_contacts = 0, point_inside = 0;
  Distribution angle;             // rad
  Distribution depth_difference;  // Box2D units
  Distribution vertex_error, point_height, half_depth_error;
  Distribution chord_error;           // relative to its allowance (<= 1 passes)
  Distribution point_overshoot;       // face contacts: / Box2D's depth
  Distribution point_tangent_offset;  // one point: / |P1P2|
  int box2d_dropped_vertex = 0;       // Box2D keeps one of >= 2 submerged vertices (not a violation)
  int angle_over = 0, depth_over = 0, vertex_over = 0, count_mismatch = 0, point_off_face = 0, chord_over = 0,
      half_depth_over = 0, point_outside = 0;
  std::vector<PlateComparison> worst;
  std::vector<std::string> violations;
  bool passed() const { return violations.empty(); }
};

struct PlateCheckOptions {
  int random_polygons = 10000;
  uint64_t seed = 1;
  double lattice_diameter = 30.0;  // cm; 0: no lattice cells
  ContactHook hook;
};

PlateCheckReport run_plate_check(const PlateCheckOptions& options);
void print_plate_report(std::FILE* out, const PlateCheckReport& report, bool verbose);

// One polygon dropped on the plate (our World, no beams) and on a static box (b2World).
struct DropComparison {
  std::string name;
  double speed = 0;                                                // cm/s before the impact
  Vec2 ours_velocity, box2d_velocity;                              // cm/s after
  double ours_spin = 0, box2d_spin = 0;                            // rad/s after
  double direction_angle = 0, angle_tolerance = 0;                 // rad
  double ours_tangential_change = 0, box2d_tangential_change = 0;  // |dv . tangent| / speed
  double restitution = 0;                                          // Box2D's, ours measured flat at normal incidence
  double ours_normal_ratio = 0;                                    // -v_n after / v_n before
  double contact_time = 0;                                         // s, ours
  bool ours_separated = false, box2d_separated = false;
};

struct PlateDynamicReport {
  std::vector<DropComparison> drops;
  std::vector<std::string> violations;
  bool passed() const { return violations.empty(); }
};

PlateDynamicReport run_plate_dynamic_check();
void print_plate_dynamic_report(std::FILE* out, const PlateDynamicReport& report);

// Prints a summary; returns 0 when every bound holds, 1 otherwise.
int check_contacts_command(const CheckContactsArgs& args);

}  // namespace fragsim
