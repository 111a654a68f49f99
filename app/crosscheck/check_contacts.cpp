// SPDX-License-Identifier: GPL-3.0-or-later
// `fragsim check-contacts`: our convex-pair contact (sim/contact.h) against Box2D 2.4.1.
//
// Sections: bounds | polygons for Box2D | one pair | random pairs | compressed lattice |
//           statistics and bounds | dynamic check | plate check (static) | plate check (dynamic) |
//           printing and the command
//
// What is compared, and why the two models differ by design:
// - Box2D's manifold normal is the outward normal of one polygon's face (the reference face: the
//   axis of least penetration, b2CollidePolygons). Ours is perpendicular to the contact line
//   P1P2 joining the two boundary crossings. Both P1 and P2 lie in the overlap, and the overlap
//   lies between the reference face and the incident polygon's deepest point, a slab of width
//   d (Box2D's depth on that axis). So the chord is tilted from the face by at most asin(d/|P1P2|),
//   and so is our normal from Box2D's: that is the bound asserted, pair by pair. A vertex poking
//   into a face (Box2D: one manifold point) makes a triangle whose base P1P2 lies on the face:
//   the normals agree to rounding. Two nearly parallel faces (two points) make a thin
//   quadrilateral whose chord may run corner to corner: the normals differ by ~ d/|P1P2|.
// - Depth. Ours, A/|P1P2|, is the mean depth over the contact line; Box2D's separations are the
//   depths of the clipped incident points. For a triangle (one point) the mean is half the
//   deepest, for a thin trapezoid (two points) it is the mean of the two: compared against those.
// - Force point. Ours is the midpoint of P1P2; Box2D's contact is the segment between its two
//   manifold points (each half-way between an incident point and the face). Where the overlap is a
//   thin strip along a face (two points), ours must lie on that segment; where a vertex pokes in
//   (one point), ours sits on the face between the crossings, Box2D's at the vertex: reported.
//   Box2D's points must lie in (within the slab depth of) our overlap polygon.
// - Dynamics. Box2D resolves a contact with one velocity impulse per manifold point (restitution
//   as a velocity target); ours is a stiff overlap-area force integrated through the collision.
//   With friction off both transfer momentum along the normal, so post-collision velocities agree
//   in direction; energies need not (our force is not conservative, docs/model.md#contact-law).
//
// The plate (sim/plate.h) against Box2D's polygon on a static box whose top face is the surface,
// away from the box's corners. Here the two share the geometry exactly, so most is compared to
// float rounding:
// - Normal: Box2D's reference face is the box's top face (a polygon face can win only by 5e-4 of
//   separation, which the box's 3 units of face beyond the polygon deny it), so its normal is the
//   plate's; ours is the plate's by construction. Agreement to rounding, on every contact.
// - Depth: Box2D's incident edge holds the polygon's deepest vertex, so its deepest separation is
//   our deepest vertex's depth below the surface. Its manifold points, moved back by half their
//   separation along the normal, are submerged vertices of ours, at that depth.
// - Contact line: ours is the chord P1P2 on the surface, Box2D has no such thing; rays cast along
//   the face line onto Box2D's polygon find the same two crossings, and our force point must be
//   their midpoint (and on Box2D's face line). For a vertex poking in (one vertex submerged) the
//   overlap is the triangle P1 v P2, so A/|P1P2| is exactly half Box2D's depth.
// - What differs by design: Box2D's manifold is a point pair for its solver (the incident edge's
//   submerged ends), ours an area law with one force at the chord's midpoint. For thin face
//   contacts ours lies on Box2D's segment (the pairs' bound); for a vertex poking in Box2D's point
//   is the vertex, ours the chord's midpoint: the offset is reported, not bounded.
// - Drops: one polygon falls on the plate in our World and on the box in a b2World, friction 0;
//   rebound directions compared as for the pairs, tangential velocity kept by both.
#include "app/crosscheck/check_contacts.h"

#include <box2d/b2_distance.h>
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "sim/clip.h"
#include "sim/lattice.h"
#include "sim/model.h"
#include "sim/plate.h"
#include "sim/polygon.h"
#include "sim/random.h"
#include "sim/world.h"

namespace fragsim {
namespace {

// ---------------------------------------------------------------- bounds

// Overlap yes/no. Box2D is single precision: vertices of magnitude ~1 carry 6e-8 rounding and
// its separations a few times that; 1e-5 is ~100 float ulps. We call an overlap of area up to
// 1e-10 of the smaller polygon touching (kTouchingAreaFraction), which a sharp vertex reaches at a
// depth of ~1e-5. A pair is "borderline" when Box2D's depth (or gap) is within 1e-5 of zero, or
// our exact overlap area is below 100 times our touching tolerance: either engine may call it
// touching. Everything else must agree.
constexpr double kBorderlineDepth = 1e-5;
constexpr double kBorderlineAreaFraction = 100 * kTouchingAreaFraction;
// Box2D 2.4.1's b2CollidePolygons prefers polygon A's face unless B's separation is larger by
// 0.1 linear slop (5e-4); the incident edge of that face can then miss its side planes and the
// manifold comes back empty although the polygons overlap (b2Distance: distance 0). Seen in
// 15 of 3e5 random pairs (30 seeds), never in the lattice; counted apart, accepted up to 1e-3.
constexpr double kBox2dMissedFraction = 1e-3;

// Overlaps up to 5 % of the smaller polygon's equal-area diameter are "small" (the lattice
// compressed by 1 % overlaps by ~1 %): compared in detail.
constexpr double kSmallDepthFraction = 0.05;
// Of those, "thin" ones have a slab depth d at most 1/4 of |P1P2|: a sliver along a contact line,
// the picture behind the paper's P1P2 (the lattice at 1 % compression has d/|P1P2| ~ 1/100).
// Where a sharp vertex pokes in about as deep as its contact line is long, only the angle bound
// applies (and where d >= |P1P2| none).
constexpr double kThinRatio = 0.25;

// Normal. Asserted for every small overlap: the angle between the lines of the two normals is at
// most asin(d/|P1P2|) (the slab argument at the top of the file) plus a slack for Box2D's float
// normal (~1e-7 rad) and depth (~1e-7 absolute, against |P1P2| >= ~1e-2). Thin overlaps must
// also point the same way (angle < 90 deg): both push b away from a.
constexpr double kAngleSlack = 1e-5;

// Depth, against Box2D's mean depth over our contact line (see compare_pair). Its error comes
// from the end pieces of the overlap, each of relative size ~ (d/|P1P2|) cot(angle of the side
// edge to the face). Thin lattice neighbours (two parallel sides, side edges meeting at the
// Voronoi vertices at >= ~35 deg) are asserted pair by pair: |error| <= 3 d/|P1P2| (measured up
// to 1.7). Random thin overlaps have sharper corners (measured up to 5.5 d/|P1P2|): their
// distribution is asserted, median <= 1 % and 95th percentile <= 10 % (measured 0.04 %, 4 %).
constexpr double kDepthErrorLattice = 3.0;
constexpr double kDepthErrorMedian = 0.01;
constexpr double kDepthError95 = 0.1;

// Force point, for thin face contacts (two Box2D points spanning at least half of |P1P2|). Our
// contact line is Box2D's segment s plus the end pieces e1, e2 where the incident polygon's side
// edges rise to the face (e = d cot(angle of the side edge to the face)). With e1, e2 >= 0 and
// s >= |P1P2|/2 the midpoint of P1P2 lies on the segment. An acute incident vertex makes e < 0
// and lets the midpoint pass the end by up to |e|: allowed up to 2 d (side edges at >= 27 deg;
// measured at most 0.99 d over 30 seeds) plus 5 % of s, and off the segment's line by at most d.
constexpr double kPointOvershootSlab = 2.0;
constexpr double kPointSegmentSlack = 0.05;

constexpr double kFloatLength = 1e-6;  // absolute length slack for Box2D's float geometry

// Mean Y of the paper (dyn/cm^2): only scales our force, not its direction or point.
constexpr double kY = 1e10;

// ---------------------------------------------------------------- polygons for Box2D

using Polygon = std::vector<Vec2>;

// Rounds to the float values Box2D will hold, so that both engines see the same polygon.
Polygon to_float_values(const Polygon& p) {
  Polygon out;
  out.reserve(p.size());
  for (const Vec2& v : p) out.emplace_back(static_cast<float>(v.x()), static_cast<float>(v.y()));
  return out;
}

// Box2D welds vertices closer than 0.0025 and rebuilds the convex hull (dropping exactly
// collinear ones). Returns false unless every vertex survives unchanged (Box2D may start the
// cycle elsewhere) and the polygon has 3..8 vertices.
bool make_box2d_polygon(const Polygon& p, b2PolygonShape* shape) {
  const int n = static_cast<int>(p.size());
  if (n < 3 || n > b2_maxPolygonVertices) return false;
  if (!(polygon_signed_area(p.data(), n) > 0)) return false;
  // Keep clear of the weld distance and of degenerate turns, where Set would assert.
  for (int k = 0; k < n; ++k) {
    const Vec2 e0 = p[k] - p[(k + n - 1) % n], e1 = p[(k + 1) % n] - p[k];
    if (e1.norm() < 1.2 * 0.5 * b2_linearSlop) return false;
    if (!(cross(e0, e1) > 0)) return false;
  }
  b2Vec2 vertices[b2_maxPolygonVertices];
  for (int k = 0; k < n; ++k) vertices[k].Set(static_cast<float>(p[k].x()), static_cast<float>(p[k].y()));
  shape->Set(vertices, n);
  shape->m_radius = 0.0f;
  if (shape->m_count != n) return false;
  int start = -1;
  for (int k = 0; k < n && start < 0; ++k)
    if (shape->m_vertices[k].x == vertices[0].x && shape->m_vertices[k].y == vertices[0].y) start = k;
  if (start < 0) return false;
  for (int k = 0; k < n; ++k) {
    const b2Vec2& v = shape->m_vertices[(start + k) % n];
    if (v.x != vertices[k].x || v.y != vertices[k].y) return false;
  }
  return true;
}

// ---------------------------------------------------------------- one pair

double angle_between(const Vec2& a, const Vec2& b) { return std::atan2(std::abs(cross(a, b)), a.dot(b)); }

// Distance of p from a CCW convex polygon (0 inside).
double distance_to_convex(const Vec2* polygon, int n, const Vec2& p) {
  if (n < 3) return INFINITY;
  bool inside = true;
  double best = INFINITY;
  for (int k = 0; k < n; ++k) {
    const Vec2 q0 = polygon[k], d = polygon[(k + 1) % n] - q0;
    if (cross(d, p - q0) < 0) inside = false;
    const double t = std::clamp((p - q0).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (q0 + t * d - p).norm());
  }
  return inside ? 0.0 : best;
}

// Compares one pair (a, b already float values, CCW, Box2D shapes made from them).
PairComparison compare_pair(const Polygon& a, const Polygon& b, const b2PolygonShape& shape_a,
                            const b2PolygonShape& shape_b, const ContactHook& hook) {
  PairComparison c;
  c.a = a;
  c.b = b;
  const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size());

  // Ours, as the world calls it (sim/world.cpp clip_candidates).
  const PolygonProperties pa = polygon_properties(a, 1, 1), pb = polygon_properties(b, 1, 1);
  const double min_area = std::min(pa.area, pb.area);
  c.ours_overlap = compute_contact(a.data(), na, pa.centroid, pa.equal_area_diameter, b.data(), nb, pb.centroid,
                                   pb.equal_area_diameter, min_area, kY, &c.contact);
  if (c.ours_overlap && hook) hook(&c.contact);
  ConvexOverlap overlap;
  convex_overlap(a.data(), na, b.data(), nb, &overlap, kTouchingAreaFraction * min_area);
  const Vec2 p1 = overlap.first_crossing, p2 = overlap.second_crossing;
  if (c.ours_overlap) {
    c.crossings = overlap.crossing_count;
    if (c.crossings == 2) {
      c.chord_length = (p2 - p1).norm();
      c.ours_depth = c.chord_length > 0 ? overlap.area / c.chord_length : 0;
    } else {
      c.ours_depth = std::sqrt(overlap.area);  // no contact line: a length of the overlap
    }
  }

  // Box2D, in the same frame (identity transforms).
  b2Transform identity;
  identity.SetIdentity();
  b2Manifold manifold;
  b2CollidePolygons(&manifold, &shape_a, identity, &shape_b, identity);
  c.box2d_points = manifold.pointCount;
  if (manifold.pointCount > 0) {
    b2WorldManifold world;
    world.Initialize(&manifold, identity, 0.0f, identity, 0.0f);
    c.box2d_face_a = manifold.type == b2Manifold::e_faceA;
    c.box2d_normal = Vec2(world.normal.x, world.normal.y);
    double deepest = 0;
    for (int k = 0; k < manifold.pointCount; ++k) {
      c.box2d_point[k] = Vec2(world.points[k].x, world.points[k].y);
      c.box2d_separation[k] = world.separations[k];
      deepest = std::min(deepest, static_cast<double>(world.separations[k]));
    }
    c.box2d_depth = -deepest;
    // Slab of the reference face: its outward normal and a point on it; the incident polygon's
    // deepest vertex below it (Box2D's SAT separation on that axis, recomputed in double).
    const Vec2 outward = c.box2d_face_a ? c.box2d_normal : Vec2(-c.box2d_normal);
    const Vec2 face_point(manifold.localPoint.x, manifold.localPoint.y);
    const Polygon& incident = c.box2d_face_a ? b : a;
    double lowest = 0;
    for (const Vec2& v : incident) lowest = std::min(lowest, outward.dot(v - face_point));
    c.slab_depth = -lowest;
  } else {
    b2DistanceInput input;
    input.proxyA.Set(&shape_a, 0);
    input.proxyB.Set(&shape_b, 0);
    input.transformA = identity;
    input.transformB = identity;
    input.useRadii = false;
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput output;
    b2Distance(&output, &cache, &input);
    c.box2d_depth = -static_cast<double>(output.distance);
    c.box2d_missed = output.distance <= 0;  // GJK finds them intersecting, the manifold is empty
  }

  // Overlap yes/no.
  const bool box2d_overlap = c.box2d_points > 0 && c.box2d_depth > 0;
  const double exact_area = convex_overlap_area(a.data(), na, b.data(), nb);
  c.borderline = (!c.box2d_missed && std::abs(c.box2d_depth) <= kBorderlineDepth) ||
                 (exact_area > 0 && exact_area <= kBorderlineAreaFraction * min_area);
  c.agree = c.ours_overlap == box2d_overlap;
  if (c.borderline || !c.ours_overlap || !box2d_overlap) return c;

  c.angle = angle_between(c.contact.normal, c.box2d_normal);
  c.line_angle = std::min(c.angle, M_PI - c.angle);
  const double size = std::min(pa.equal_area_diameter, pb.equal_area_diameter);
  c.small = c.crossings == 2 && c.box2d_depth <= kSmallDepthFraction * size && c.chord_length > 0;
  if (!c.small) return c;
  c.thin = c.slab_depth <= kThinRatio * c.chord_length;

  // No bound where the slab is as deep as the contact line is long (a sharp vertex poking in).
  const double slab_ratio = (c.slab_depth + kFloatLength) / c.chord_length;
  c.angle_bound = slab_ratio < 1 ? std::asin(slab_ratio) + kAngleSlack : M_PI;

  // Box2D's contact along its face: tangent coordinates of its points and of our force point.
  const Vec2 tangent = perp(c.box2d_normal);
  const Vec2 ours = c.contact.point;
  double low = tangent.dot(c.box2d_point[0]), high = low;
  if (c.box2d_points == 2) {
    low = std::min(low, tangent.dot(c.box2d_point[1]));
    high = std::max(high, tangent.dot(c.box2d_point[1]));
  }
  c.segment_length = high - low;
  c.face_contact = c.thin && c.box2d_points == 2 && c.segment_length >= 0.5 * c.chord_length;

  // Depth. Box2D's incident points have depths d1, d2 and span s along the face; our contact line
  // spans |P1P2| = s + e1 + e2, the ends e1, e2 being where the incident polygon's side edges rise
  // to the face (triangles of depth d1, d2). Taking e1 = e2, the overlap's area is
  // (d1 + d2)/2 * (|P1P2| + s)/2, so the mean depth over our line is
  // (d1 + d2)/2 * (1 + s/|P1P2|)/2: the mean depth of a trapezoid (s = |P1P2|), half the depth of
  // a triangle (one point, s = 0). Exact for those two; e1 != e2 errs by (e1-e2)(d1-d2)/4.
  const double d1 = -c.box2d_separation[0], d2 = c.box2d_points == 2 ? -c.box2d_separation[1] : d1;
  c.depth_expected = 0.5 * (d1 + d2) * 0.5 * (1 + std::min(1.0, c.segment_length / c.chord_length));
  c.depth_ratio = c.ours_depth / c.box2d_depth;
  c.depth_error = c.depth_expected > 0 ? c.ours_depth / c.depth_expected - 1 : INFINITY;

  // Force point.
  if (c.face_contact) {
    const double along = tangent.dot(ours);
    c.point_overshoot = std::max({0.0, low - along, along - high});
    c.point_offset = std::abs(c.box2d_normal.dot(ours - 0.5 * (c.box2d_point[0] + c.box2d_point[1])));
    const double allowed = kPointOvershootSlab * c.slab_depth + kPointSegmentSlack * c.segment_length;
    c.point_inside = c.point_overshoot <= allowed && c.point_offset <= c.slab_depth + kFloatLength;
  } else {
    c.point_tangent_offset = std::abs(tangent.dot(ours) - 0.5 * (low + high)) / c.chord_length;
  }
  // Box2D's points (half-way between an incident point and the face) lie in the overlap, up to
  // the reference polygon's corners cutting the slab: within the slab depth of our overlap.
  Vec2 polygon[2 * kMaxPolygonVertices + 2];
  const int count = convex_intersection(a.data(), na, b.data(), nb, polygon);
  for (int k = 0; k < c.box2d_points; ++k)
    c.box2d_point_distance = std::max(c.box2d_point_distance, distance_to_convex(polygon, count, c.box2d_point[k]));
  return c;
}

// ---------------------------------------------------------------- random pairs

Polygon translated(const Polygon& p, const Vec2& t) {
  Polygon out(p);
  for (Vec2& v : out) v += t;
  return out;
}

// A random convex polygon of 3..8 vertices, about `diameter` across, centroid at the origin:
// sorted angles on a circle, then stretched and turned (affine maps keep it convex).
Polygon random_convex(Random& random, double diameter) {
  for (;;) {
    const int n = 3 + static_cast<int>(random.uniform() * 6);
    std::vector<double> angles(n);
    for (double& t : angles) t = 2 * M_PI * random.uniform();
    std::sort(angles.begin(), angles.end());
    const double aspect = 0.35 + 0.65 * random.uniform();
    const double turn = 2 * M_PI * random.uniform();
    const double c = std::cos(turn), s = std::sin(turn);
    Polygon p;
    for (double t : angles) p.push_back(rotate(0.5 * diameter * Vec2(std::cos(t), aspect * std::sin(t)), c, s));
    bool ok = polygon_signed_area(p.data(), n) > 0.05 * diameter * diameter;
    for (int k = 0; k < n && ok; ++k) {
      const Vec2 e0 = p[k] - p[(k + n - 1) % n], e1 = p[(k + 1) % n] - p[k];
      ok = e1.norm() > 0.02 * diameter && cross(e0, e1) > 1e-3 * e0.norm() * e1.norm();
    }
    if (!ok) continue;
    return translated(p, -polygon_properties(p, 1, 1).centroid);
  }
}

// Largest t for which b + t u still overlaps a (both convex, overlapping at t = 0): the
// intersection of the separating-axis intervals over every edge normal.
double touching_translation(const Polygon& a, const Polygon& b, const Vec2& u) {
  double t_max = INFINITY;
  auto axes_of = [&](const Polygon& p) {
    const int n = static_cast<int>(p.size());
    for (int k = 0; k < n; ++k) {
      const Vec2 axis = perp(p[(k + 1) % n] - p[k]);
      double a_min = INFINITY, a_max = -INFINITY, b_min = INFINITY, b_max = -INFINITY;
      for (const Vec2& v : a) a_min = std::min(a_min, axis.dot(v)), a_max = std::max(a_max, axis.dot(v));
      for (const Vec2& v : b) b_min = std::min(b_min, axis.dot(v)), b_max = std::max(b_max, axis.dot(v));
      const double rate = axis.dot(u);
      if (rate > 0) t_max = std::min(t_max, (a_max - b_min) / rate);
      if (rate < 0) t_max = std::min(t_max, (a_min - b_max) / rate);
    }
  };
  axes_of(a);
  axes_of(b);
  return t_max;
}

// Depth of the placement along u (positive: overlapping), drawn from a mixture that covers
// separated, touching, small and large overlaps.
double random_placement_depth(Random& random, double t_touch) {
  const double r = random.uniform();
  if (r < 0.15) return -0.1 * random.uniform();  // separated
  if (r < 0.25) {                                // near touching: +-1e-7 .. 1e-3
    const double sign = random.uniform() < 0.5 ? -1 : 1;
    return sign * std::pow(10.0, -7 + 4 * random.uniform());
  }
  if (r < 0.75) return 0.03 * random.uniform();  // small
  return t_touch * random.uniform();             // large, up to concentric
}

// ---------------------------------------------------------------- statistics and bounds

Distribution distribution(std::vector<double> values) {
  Distribution d;
  d.count = static_cast<int>(values.size());
  if (values.empty()) return d;
  std::sort(values.begin(), values.end());
  auto rank = [&](double q) {  // nearest rank
    const size_t k = static_cast<size_t>(std::ceil(q * static_cast<double>(values.size())));
    return values[std::min(values.size(), std::max<size_t>(k, 1)) - 1];
  };
  d.median = rank(0.5);
  d.p95 = rank(0.95);
  d.max = values.back();
  return d;
}

struct Accumulator {
  StaticCheckReport report;
  std::vector<double> angle_all, angle_one, angle_two, angle_lattice, angle_to_bound;
  std::vector<double> ratio_one, ratio_two, depth_thin, depth_lattice, overshoot, tangent_offset;
  // Worst cases, (score, pair), per kind.
  std::vector<std::pair<double, PairComparison>> disagreements, worst_angle, worst_lattice, worst_depth, worst_point;

  static void keep(std::vector<std::pair<double, PairComparison>>* list, double score, const PairComparison& c) {
    constexpr size_t kKept = 3;
    if (list->size() == kKept && score <= list->back().first) return;
    list->emplace_back(score, c);
    std::sort(list->begin(), list->end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    if (list->size() > kKept) list->pop_back();
  }

  void add(const PairComparison& c) {
    StaticCheckReport& r = report;
    ++r.compared;
    if (c.borderline) {
      ++r.borderline;
      return;
    }
    if (!c.agree) {
      ++r.disagree;
      if (c.box2d_missed && c.ours_overlap) ++r.box2d_missed;
      keep(&disagreements, std::abs(c.box2d_depth) + c.ours_depth, c);
      return;
    }
    if (!c.ours_overlap) {
      ++r.both_clear;
      return;
    }
    ++r.both_overlap;
    if (!c.small) {
      ++r.large;
      if (c.angle > M_PI / 2) ++r.opposite_normals_large;
      return;
    }
    ++r.small;
    angle_all.push_back(c.angle);
    if (c.box2d_points == 1) {
      ++r.small_one_point;
      angle_one.push_back(c.angle);
      ratio_one.push_back(c.depth_ratio);
    } else {
      ++r.small_two_points;
      angle_two.push_back(c.angle);
      ratio_two.push_back(c.depth_ratio);
    }
    if (c.angle_bound < M_PI) {
      angle_to_bound.push_back(c.line_angle / c.angle_bound);
      if (c.line_angle > c.angle_bound) ++r.angle_over_bound;
    }
    keep(&worst_angle, c.line_angle / c.angle_bound, c);
    if (c.shared_side) {
      ++r.lattice_neighbours;
      angle_lattice.push_back(c.angle);
      keep(&worst_lattice, c.angle, c);
      if (c.thin) {
        depth_lattice.push_back(std::abs(c.depth_error));
        const double bound = kDepthErrorLattice * c.slab_depth / c.chord_length;
        if (!(std::abs(c.depth_error) <= bound)) ++r.depth_lattice_over_bound;
      }
    }
    if (!c.thin) return;
    ++r.thin;
    if (c.angle >= M_PI / 2) ++r.opposite_normals_thin;
    depth_thin.push_back(std::abs(c.depth_error));
    keep(&worst_depth, std::abs(c.depth_error), c);
    if (c.face_contact) {
      ++r.face_contacts;
      (c.point_inside ? r.point_inside : r.point_outside) += 1;
      overshoot.push_back(c.point_overshoot / c.slab_depth);
      const double offset_excess = c.point_offset / (c.slab_depth + kFloatLength) - 1;
      keep(&worst_point, std::max(c.point_overshoot / c.slab_depth, offset_excess), c);
    } else {
      tangent_offset.push_back(c.point_tangent_offset);
    }
    if (c.box2d_point_distance > c.slab_depth + kFloatLength) ++r.box2d_point_off_overlap;
  }

  void violation(const char* format, double a, double b = 0) {
    char line[256];
    std::snprintf(line, sizeof line, format, a, b);
    report.violations.push_back(line);
  }

  StaticCheckReport finish() {
    StaticCheckReport& r = report;
    const int decided = r.compared - r.borderline;
    r.agreement = decided > 0 ? static_cast<double>(decided - r.disagree) / decided : 1.0;
    r.angle_all = distribution(angle_all);
    r.angle_one_point = distribution(angle_one);
    r.angle_two_points = distribution(angle_two);
    r.angle_lattice = distribution(angle_lattice);
    r.angle_to_bound = distribution(angle_to_bound);
    r.depth_ratio_one_point = distribution(ratio_one);
    r.depth_ratio_two_points = distribution(ratio_two);
    r.depth_error_thin = distribution(depth_thin);
    r.depth_error_lattice = distribution(depth_lattice);
    r.point_overshoot = distribution(overshoot);
    r.point_tangent_offset = distribution(tangent_offset);
    for (auto* list : {&disagreements, &worst_angle, &worst_lattice, &worst_depth, &worst_point})
      for (auto& entry : *list) r.worst.push_back(entry.second);

    if (r.disagree > r.box2d_missed)
      violation("%.0f pairs outside the borderline band disagree on overlap", r.disagree - r.box2d_missed);
    if (r.box2d_missed > kBox2dMissedFraction * decided)
      violation("Box2D's manifold misses %.0f overlaps, over %.1e of the pairs", r.box2d_missed, kBox2dMissedFraction);
    if (r.angle_over_bound > 0)
      violation("%.0f small overlaps have normals further apart than asin(d/|P1P2|) + %.0e rad", r.angle_over_bound,
                kAngleSlack);
    if (r.opposite_normals_thin > 0)
      violation("%.0f thin overlaps have normals pointing apart (over 90 deg)", r.opposite_normals_thin);
    if (r.depth_lattice_over_bound > 0)
      violation("%.0f lattice neighbours have a depth error over %.0f d/|P1P2|", r.depth_lattice_over_bound,
                kDepthErrorLattice);
    if (!(r.depth_error_thin.median <= kDepthErrorMedian) || !(r.depth_error_thin.p95 <= kDepthError95))
      violation("thin overlaps: depth error median %.3g, 95th percentile %.3g (bounds 0.01, 0.1)",
                r.depth_error_thin.median, r.depth_error_thin.p95);
    if (r.point_outside > 0)
      violation("%.0f thin face contacts have the force point off Box2D's segment", r.point_outside);
    if (r.box2d_point_off_overlap > 0)
      violation("%.0f thin overlaps have a Box2D point off our overlap polygon", r.box2d_point_off_overlap);
    if (r.small == 0 || r.thin == 0 || r.face_contacts == 0)
      violation("too few small overlaps were compared (%.0f)", r.small);
    return r;
  }
};

}  // namespace

StaticCheckReport run_static_check(const StaticCheckOptions& options) {
  Accumulator accumulator;
  StaticCheckReport& r = accumulator.report;

  // Random convex pairs, ~1 unit across.
  Random random(options.seed);
  for (int pair = 0; pair < options.random_pairs; ++pair) {
    const Polygon a = random_convex(random, 0.6 + 0.8 * random.uniform());
    const Polygon b0 = random_convex(random, 0.6 + 0.8 * random.uniform());
    const double direction = 2 * M_PI * random.uniform();
    const Vec2 u(std::cos(direction), std::sin(direction));
    const double t_touch = touching_translation(a, b0, u);
    const Polygon fa = to_float_values(a);
    const Polygon fb = to_float_values(translated(b0, (t_touch - random_placement_depth(random, t_touch)) * u));
    b2PolygonShape sa, sb;
    ++r.random_pairs;
    if (!make_box2d_polygon(fa, &sa) || !make_box2d_polygon(fb, &sb)) {
      ++r.skipped_pairs;
      continue;
    }
    PairComparison c = compare_pair(fa, fb, sa, sb, options.hook);
    c.source = PairComparison::Source::kRandom;
    c.index = pair;
    accumulator.add(c);
  }

  // Every touching or overlapping pair of a disc lattice whose centroids are pulled towards the
  // centre by `compression` (shapes unchanged), in units of the cell.
  if (options.lattice_diameter > 0) {
    LatticeDef lattice;
    lattice.seed = options.seed;
    lattice.diameter = options.lattice_diameter;
    const Model model = build_model(build_lattice(lattice), 5.0, 5e9, kY, lattice.cell);
    const int n = model.polygon_count;
    const double unit = lattice.cell;  // cm per Box2D unit
    r.lattice_polygons = n;
    std::vector<Vec2> centre(n);
    std::vector<Polygon> local(n);
    std::vector<uint8_t> usable(n, 1);
    for (int k = 0; k < n; ++k) {
      centre[k] = (1 - options.compression) * model.initial_position[k] / unit;
      for (int v = model.vertex_begin[k]; v < model.vertex_begin[k + 1]; ++v)
        local[k].push_back(model.local_vertices[v] / unit);
      b2PolygonShape probe;
      if (model.vertex_count(k) > b2_maxPolygonVertices) {
        usable[k] = 0;
        ++r.skipped_polygons_over_8;
      } else if (!make_box2d_polygon(to_float_values(local[k]), &probe)) {
        usable[k] = 0;
        ++r.skipped_polygons_welded;
      }
    }
    std::vector<std::pair<int, int>> sides;  // neighbours: the pairs joined by a beam
    for (int b = 0; b < model.beam_count; ++b) sides.emplace_back(model.beam_i[b], model.beam_j[b]);
    std::sort(sides.begin(), sides.end());
    for (int i = 0; i < n; ++i)
      for (int j = i + 1; j < n; ++j) {
        const double reach = (model.bounding_radius[i] + model.bounding_radius[j]) / unit;
        if ((centre[j] - centre[i]).squaredNorm() > reach * reach) continue;
        ++r.lattice_candidate_pairs;
        if (!usable[i] || !usable[j]) {
          ++r.skipped_pairs;
          continue;
        }
        const Vec2 origin = 0.5 * (centre[i] + centre[j]);  // pair frame: small coordinates for floats
        const Polygon fa = to_float_values(translated(local[i], centre[i] - origin));
        const Polygon fb = to_float_values(translated(local[j], centre[j] - origin));
        b2PolygonShape sa, sb;
        if (!make_box2d_polygon(fa, &sa) || !make_box2d_polygon(fb, &sb)) {
          ++r.skipped_pairs;
          continue;
        }
        PairComparison c = compare_pair(fa, fb, sa, sb, options.hook);
        c.source = PairComparison::Source::kLattice;
        c.shared_side = std::binary_search(sides.begin(), sides.end(), std::make_pair(i, j));
        c.index = i;
        c.index_b = j;
        accumulator.add(c);
      }
  }
  return accumulator.finish();
}

// ---------------------------------------------------------------- dynamic check

namespace {

constexpr double kDensity = 5.0;     // g/cm^3, the paper's rho (unit thickness)
constexpr double kOursStep = 1e-7;   // s; omega*dt of the contact spring ~ 5e-3
constexpr double kBox2dStep = 1e-5;  // s; 100 cm/s moves 1e-3 cm per step
constexpr int kBox2dVelocityIterations = 100;
constexpr int kBox2dPositionIterations = 50;
// Post-collision velocity directions agree within 0.5 degree at 10 cm/s, a tolerance that grows
// as (speed / 10 cm/s)^(2/3). Box2D's impulse is instantaneous; our overlap force acts for a time
// tau while the polygons turn, so the face (and normal) turns and the lever arms change by
// ~ omega tau. A corner makes an overlap of area ~ depth^2, a force ~ depth^2: tau ~ v^(-1/3),
// spin ~ v, so omega tau ~ v^(2/3) (measured: 0.27, 1.25, 5.9 deg at 10, 100, 1000 cm/s, the
// moving polygon in the corner case; face contacts stay under 0.2 deg). The engines converge as
// the collision becomes impulsive. Box2D's float state adds ~1e-7.
constexpr double kDirectionTolerance = 0.5 * M_PI / 180;  // rad, at kReferenceSpeed
constexpr double kReferenceSpeed = 10.0;                  // cm/s
constexpr double kSpeeds[] = {10.0, 100.0};               // cm/s, the collisions are run at each

struct CollisionSetup {
  std::string name;
  Polygon polygon[2];  // cm, world frame, CCW; polygon 0 at rest, polygon 1 moving
  Vec2 velocity;       // cm/s of polygon 1
  double spin = 0;     // rad/s of polygon 1
  Vec2 normal;         // unit, from 0 towards 1 at the contact (for the restitution)
  double speed = 0;    // cm/s, |velocity|
};

Polygon rectangle(double x0, double y0, double x1, double y1) {
  return {Vec2(x0, y0), Vec2(x1, y0), Vec2(x1, y1), Vec2(x0, y1)};
}

double kinetic_energy(const Vec2* v, const double* w, const double* mass, const double* inertia) {
  double e = 0;
  for (int k = 0; k < 2; ++k) e += 0.5 * mass[k] * v[k].squaredNorm() + 0.5 * inertia[k] * w[k] * w[k];
  return e;
}

// Ours: two unbonded polygons, beams off, contacts on, integrated until 100 steps after the
// contact ends.
void collide_ours(const CollisionSetup& setup, CollisionComparison* out) {
  Tessellation t;
  t.cells = {setup.polygon[0], setup.polygon[1]};
  t.cell_x = {0, 1};
  t.cell_y = {0, 0};
  t.on_boundary = {1, 1};
  PhysicsDef def;
  def.dt = kOursStep;
  def.beams_enabled = false;
  def.breaking_enabled = false;
  def.contacts_enabled = true;
  World world(build_model(t, kDensity, 5e9, kY, 1.0), def);
  world.set_velocity(1, setup.velocity, setup.spin);
  world.initialize();
  const double e0 = world.energies().kinetic();
  bool touched = false;
  int clear_steps = 0, contact_steps = 0;
  for (int s = 0; s < 2000000 && clear_steps < 100; ++s) {
    world.step();
    if (world.contact_count() > 0) {
      touched = true;
      clear_steps = 0;
      ++contact_steps;
    } else if (touched) {
      ++clear_steps;
    }
  }
  out->ours_separated = touched && clear_steps >= 100;
  out->contact_time = contact_steps * kOursStep;
  for (int k = 0; k < 2; ++k) {
    out->ours_velocity[k] = world.velocity(k);
    out->ours_spin[k] = world.angular_velocity(k);
  }
  out->ours_energy_ratio = world.energies().kinetic() / e0;
  // Normal relative velocity of the centres after / before (the restitution where nothing spins).
  const Vec2 before = setup.velocity, after = out->ours_velocity[1] - out->ours_velocity[0];
  out->restitution = -after.dot(setup.normal) / before.dot(setup.normal);
}

// Box2D: the same polygons (1 unit = 1 cm, density per unit area = rho t), friction 0, the
// given restitution for every approach speed, no sleeping.
void collide_box2d(const CollisionSetup& setup, double restitution, CollisionComparison* out) {
  b2World world(b2Vec2(0.0f, 0.0f));
  world.SetAllowSleeping(false);
  b2Body* body[2];
  double mass[2], inertia[2];
  for (int k = 0; k < 2; ++k) {
    const PolygonProperties p = polygon_properties(setup.polygon[k], kDensity, kThickness);
    b2BodyDef body_def;
    body_def.type = b2_dynamicBody;
    body_def.position.Set(static_cast<float>(p.centroid.x()), static_cast<float>(p.centroid.y()));
    body[k] = world.CreateBody(&body_def);
    b2Vec2 vertices[b2_maxPolygonVertices];
    const int n = static_cast<int>(setup.polygon[k].size());
    for (int v = 0; v < n; ++v) {
      const Vec2 local = setup.polygon[k][v] - p.centroid;
      vertices[v].Set(static_cast<float>(local.x()), static_cast<float>(local.y()));
    }
    b2PolygonShape shape;
    shape.Set(vertices, n);
    shape.m_radius = 0.0f;
    b2FixtureDef fixture;
    fixture.shape = &shape;
    fixture.density = static_cast<float>(kDensity * kThickness);
    fixture.friction = 0.0f;
    fixture.restitution = static_cast<float>(restitution);
    fixture.restitutionThreshold = 0.0f;
    body[k]->CreateFixture(&fixture);
    b2MassData data;
    body[k]->GetMassData(&data);
    mass[k] = data.mass;
    inertia[k] = data.I - data.mass * b2Dot(data.center, data.center);  // about the centre of mass
  }
  body[1]->SetLinearVelocity(b2Vec2(static_cast<float>(setup.velocity.x()), static_cast<float>(setup.velocity.y())));
  body[1]->SetAngularVelocity(static_cast<float>(setup.spin));
  Vec2 v[2] = {Vec2::Zero(), setup.velocity};
  double w[2] = {0, setup.spin};
  const double e0 = kinetic_energy(v, w, mass, inertia);
  bool touched = false;
  int clear_steps = 0;
  for (int s = 0; s < 100000 && clear_steps < 100; ++s) {
    world.Step(static_cast<float>(kBox2dStep), kBox2dVelocityIterations, kBox2dPositionIterations);
    bool touching = false;
    for (b2Contact* c = world.GetContactList(); c; c = c->GetNext()) touching = touching || c->IsTouching();
    if (touching) {
      touched = true;
      clear_steps = 0;
    } else if (touched) {
      ++clear_steps;
    }
  }
  out->box2d_separated = touched && clear_steps >= 100;
  for (int k = 0; k < 2; ++k) {
    const b2Vec2 lv = body[k]->GetLinearVelocity();
    v[k] = Vec2(lv.x, lv.y);
    w[k] = body[k]->GetAngularVelocity();
    out->box2d_velocity[k] = v[k];
    out->box2d_spin[k] = w[k];
  }
  out->box2d_energy_ratio = kinetic_energy(v, w, mass, inertia) / e0;
}

// The moving polygon 1 arrives at `speed` (cm/s), 1e-3 cm from polygon 0 at rest.
std::vector<CollisionSetup> collision_setups(double speed) {
  std::vector<CollisionSetup> setups;
  const double gap = 1e-3;  // cm
  const Polygon square = rectangle(-1, -0.5, 0, 0.5), block = rectangle(gap, -0.3, 1 + gap, 0.3);
  // Head-on: a 1 x 0.6 cm block hits the face of a 1 cm square, centre on centre, along x.
  setups.push_back({"head-on", {square, block}, speed * Vec2(-1, 0), 0, Vec2(1, 0), speed});
  // Oblique, face on face: the same block arrives at 45 degrees and slides along the face.
  setups.push_back({"oblique face", {square, block}, speed * Vec2(-1, -1).normalized(), 0, Vec2(1, 0), speed});
  // Oblique, corner into face: a 0.8 cm square turned by 30 degrees, its corner 0.2 cm above the
  // square's centre line, arrives at 30 degrees below the horizontal and spins both polygons.
  const double angle = 30 * M_PI / 180, c = std::cos(angle), s = std::sin(angle);
  Polygon turned = rectangle(-0.4, -0.4, 0.4, 0.4);
  for (Vec2& v : turned) v = rotate(v, c, s);
  Vec2 corner = turned[0];
  for (const Vec2& v : turned)
    if (v.x() < corner.x()) corner = v;
  turned = translated(turned, Vec2(gap, 0.2) - corner);
  setups.push_back({"oblique corner", {square, turned}, speed * Vec2(-c, -s), 0, Vec2(1, 0), speed});
  return setups;
}

}  // namespace

DynamicCheckReport run_dynamic_check() {
  DynamicCheckReport report;
  char line[256];
  for (double speed : kSpeeds) {
    const std::vector<CollisionSetup> setups = collision_setups(speed);
    // Our coefficient of restitution, from the head-on case; Box2D's is set to it.
    CollisionComparison head_on;
    collide_ours(setups[0], &head_on);
    const double restitution = head_on.restitution;
    const double tolerance = kDirectionTolerance * std::pow(speed / kReferenceSpeed, 2.0 / 3.0);
    for (const CollisionSetup& setup : setups) {
      CollisionComparison c;
      c.name = setup.name;
      c.speed = speed;
      c.angle_tolerance = tolerance;
      collide_ours(setup, &c);
      c.restitution = restitution;
      collide_box2d(setup, restitution, &c);
      for (int k = 0; k < 2; ++k) {
        c.direction_angle[k] = angle_between(c.ours_velocity[k], c.box2d_velocity[k]);
        if (!(c.direction_angle[k] <= tolerance)) {
          std::snprintf(line, sizeof line,
                        "%s at %.0f cm/s: polygon %d's velocity directions differ by %.3f deg (bound %.2f)",
                        c.name.c_str(), speed, k, c.direction_angle[k] * 180 / M_PI, tolerance * 180 / M_PI);
          report.violations.push_back(line);
        }
      }
      if (!c.ours_separated || !c.box2d_separated) {
        std::snprintf(line, sizeof line, "%s at %.0f cm/s: the polygons did not separate", c.name.c_str(), speed);
        report.violations.push_back(line);
      }
      report.collisions.push_back(c);
    }
  }
  return report;
}

// ---------------------------------------------------------------- plate check (static)

namespace {

// The box: 16 x 8 units, its top face (y = 0 in the body frame, centred on the body's origin) the
// plate's surface. Polygons (<= 1.4 units across) are placed within kPlateOffset of the face's
// centre, so at least 3 units from its corners: Box2D's side planes never clip the incident edge,
// and the box's own faces are its reference (a polygon face tilted by alpha from the surface has
// a separation smaller than the top face's by >= 3 sin(alpha) minus its length times sin(alpha),
// and Box2D switches to it only if larger by 5e-4).
constexpr double kBoxHalfWidth = 8.0, kBoxHalfHeight = 4.0;
constexpr double kPlateOffset = 4.0;

// Box2D computes in the box's frame, in float: the polygon's vertices, <= ~5 units from the
// face's centre, carry ~5e-7 of rounding after the transform, its rotation's sin and cos ~6e-8
// each (we take the same float rotation, normalised in double). 1e-5 is ~20 of those.
constexpr double kPlateFloatLength = 1e-5;
// Normal: Box2D's is the box's float face normal, ours the same rotation normalised: ~1e-7 rad.
constexpr double kPlateAngleSlack = 1e-5;  // rad
// Our point on Box2D's face line, relative to the polygon's size (~1 unit): float slack.
constexpr double kPlatePointOffFace = kPlateFloatLength;

// The box as Box2D holds it, and our plate on its top face.
struct BoxPlate {
  b2PolygonShape box;
  b2Transform transform;
  Plate plate;
  Vec2 tangent;  // unit, along the surface (the box's +x)
};

BoxPlate box_plate(const Vec2& face_centre, double angle) {
  BoxPlate b;
  b.box.SetAsBox(static_cast<float>(kBoxHalfWidth), static_cast<float>(kBoxHalfHeight),
                 b2Vec2(0.0f, -static_cast<float>(kBoxHalfHeight)), 0.0f);
  b.box.m_radius = 0.0f;
  b.transform.Set(b2Vec2(static_cast<float>(face_centre.x()), static_cast<float>(face_centre.y())),
                  static_cast<float>(angle));
  b.plate.point = Vec2(b.transform.p.x, b.transform.p.y);
  b.plate.normal = Vec2(-static_cast<double>(b.transform.q.s), b.transform.q.c).normalized();
  b.tangent = Vec2(b.plate.normal.y(), -b.plate.normal.x());
  return b;
}

// Where a ray along the surface from `from` to `to` enters the polygon (Box2D's ray cast).
bool ray_entry(const b2PolygonShape& shape, const Vec2& from, const Vec2& to, Vec2* entry) {
  b2RayCastInput input;
  input.p1.Set(static_cast<float>(from.x()), static_cast<float>(from.y()));
  input.p2.Set(static_cast<float>(to.x()), static_cast<float>(to.y()));
  input.maxFraction = 1.0f;
  b2Transform identity;
  identity.SetIdentity();
  b2RayCastOutput output;
  if (!shape.RayCast(&output, input, identity, 0)) return false;
  const Vec2 p1(input.p1.x, input.p1.y), p2(input.p2.x, input.p2.y);
  *entry = p1 + static_cast<double>(output.fraction) * (p2 - p1);
  return true;
}

// Compares one polygon (float values, CCW, Box2D shape made from them) on the box plate.
PlateComparison compare_plate(const Polygon& polygon, const b2PolygonShape& shape, const BoxPlate& b,
                              const ContactHook& hook) {
  PlateComparison c;
  c.polygon = polygon;
  c.plate = b.plate;
  const Plate& plate = b.plate;
  const int n = static_cast<int>(polygon.size());

  // Ours, as the world calls it (sim/plate.cpp add_plate_forces), on the same plate.
  const PolygonProperties p = polygon_properties(polygon, 1, 1);
  c.ours_contact = compute_plate_contact(polygon.data(), n, p.equal_area_diameter, p.area, kY, plate,
                                         ContactLaw::kPaper, &c.contact);
  if (c.ours_contact && hook) hook(&c.contact);
  PlateOverlap overlap;
  clip_by_plate(polygon.data(), n, plate, &overlap);
  c.crossings = overlap.crossing_count;
  c.crossing[0] = overlap.first_crossing;
  c.crossing[1] = overlap.second_crossing;
  double lowest = INFINITY, closest_to_surface = INFINITY;
  for (const Vec2& v : polygon) {
    const double h = plate.height(v);
    lowest = std::min(lowest, h);
    closest_to_surface = std::min(closest_to_surface, std::abs(h));
    if (h < 0) ++c.submerged;
  }
  c.ours_depth = -lowest;
  if (c.crossings == 2) {
    c.chord_length = (c.crossing[1] - c.crossing[0]).norm();
    if (c.chord_length > 0) c.ours_mean_depth = overlap.area / c.chord_length;
  }

  // Box2D: the box is A, the polygon B, so the manifold's normal points from the box to the
  // polygon (the direction of the force on it, as ours).
  b2Transform identity;
  identity.SetIdentity();
  b2Manifold manifold;
  b2CollidePolygons(&manifold, &b.box, b.transform, &shape, identity);
  c.box2d_points = manifold.pointCount;
  if (manifold.pointCount > 0) {
    b2WorldManifold world;
    world.Initialize(&manifold, b.transform, 0.0f, identity, 0.0f);
    c.box2d_face_box = manifold.type == b2Manifold::e_faceA;
    c.box2d_normal = Vec2(world.normal.x, world.normal.y);
    double deepest = 0;
    for (int k = 0; k < manifold.pointCount; ++k) {
      c.box2d_point[k] = Vec2(world.points[k].x, world.points[k].y);
      c.box2d_separation[k] = world.separations[k];
      deepest = std::min(deepest, c.box2d_separation[k]);
    }
    c.box2d_depth = -deepest;
  } else {
    b2DistanceInput input;
    input.proxyA.Set(&b.box, 0);
    input.proxyB.Set(&shape, 0);
    input.transformA = b.transform;
    input.transformB = identity;
    input.useRadii = false;
    b2SimplexCache cache;
    cache.count = 0;
    b2DistanceOutput output;
    b2Distance(&output, &cache, &input);
    c.box2d_depth = -static_cast<double>(output.distance);
  }

  // Contact yes/no; borderline as for the pairs.
  const bool box2d_contact = c.box2d_points > 0 && c.box2d_depth > 0;
  c.borderline = std::abs(c.box2d_depth) <= kBorderlineDepth ||
                 (overlap.area > 0 && overlap.area <= kBorderlineAreaFraction * p.area);
  c.agree = c.ours_contact == box2d_contact;
  c.depth_difference = std::abs(c.ours_depth - c.box2d_depth);
  if (c.borderline || !c.ours_contact || !box2d_contact) return c;

  c.angle = angle_between(c.contact.normal, c.box2d_normal);

  // Box2D's points are half-way between an incident vertex (clipped by the face's side planes,
  // which here never cut) and its projection on the face: point + separation/2 * normal is a
  // vertex of the polygon, below our surface by that separation.
  for (int k = 0; k < c.box2d_points; ++k) {
    const Vec2 vertex = c.box2d_point[k] + 0.5 * c.box2d_separation[k] * c.box2d_normal;
    double nearest = INFINITY;
    for (const Vec2& v : polygon) nearest = std::min(nearest, (v - vertex).norm());
    c.vertex_error = std::max({c.vertex_error, nearest, std::abs(plate.height(vertex) - c.box2d_separation[k])});
  }
  // Box2D's incident edge is the polygon's edge most nearly anti-parallel to the face normal, one
  // of the two at the deepest vertex: it keeps that edge's submerged ends, so it reports at most
  // as many points as there are submerged vertices, and fewer where the deepest vertex's flatter
  // edge rises out of the plate while a steeper one goes to a submerged neighbour (counted).
  // Vertices within the float slack of the surface may go either way.
  c.count_mismatch = closest_to_surface > kPlateFloatLength && c.box2d_points > c.submerged;
  c.box2d_dropped_vertex = closest_to_surface > kPlateFloatLength && c.box2d_points < std::min(2, c.submerged);

  if (c.crossings != 2) return c;  // wholly in the plate: our point is the centroid

  // Our force point lies on Box2D's face line (the projection of its incident points).
  const Vec2 face_point = c.box2d_point[0] - 0.5 * c.box2d_separation[0] * c.box2d_normal;
  c.point_height = std::abs(c.box2d_normal.dot(c.contact.point - face_point));

  // Our point is the midpoint of P1P2, where the boundary crosses the surface. Box2D finds the
  // same two points by casting rays along the face line onto the polygon from either side. A
  // crossing on an edge at angle beta to the surface moves by (line offset)/sin(beta) when the
  // line moves, so the allowance is the float slack times (1 + 1/sin(beta1) + 1/sin(beta2)) / 2.
  double reach = 1.0;  // bounding radius + 1: the rays start outside the polygon
  for (const Vec2& v : polygon) reach = std::max(reach, (v - p.centroid).norm() + 1.0);
  const Vec2 centre = p.centroid - plate.height(p.centroid) * plate.normal;  // on the surface
  c.box2d_chord = ray_entry(shape, centre - reach * b.tangent, centre + reach * b.tangent, &c.box2d_chord_end[0]) &&
                  ray_entry(shape, centre + reach * b.tangent, centre - reach * b.tangent, &c.box2d_chord_end[1]);
  double allowance = 1;
  for (int k = 0; k < n; ++k) {
    const Vec2 v0 = polygon[k], v1 = polygon[(k + 1) % n];
    if ((plate.height(v0) < 0) == (plate.height(v1) < 0)) continue;
    const Vec2 edge = v1 - v0;
    allowance += 0.5 / std::max(1e-6, std::abs(plate.normal.dot(edge)) / edge.norm());
  }
  c.chord_error = c.box2d_chord ? (c.contact.point - 0.5 * (c.box2d_chord_end[0] + c.box2d_chord_end[1])).norm() /
                                      (kPlateFloatLength * allowance)
                                : INFINITY;

  // A vertex poking in (one vertex submerged): the overlap is the triangle P1 v P2, whose area
  // is |P1P2| d / 2 exactly, d the vertex's depth: A/|P1P2| is half Box2D's depth.
  if (c.submerged == 1 && c.chord_length > 0) c.half_depth_error = std::abs(c.ours_mean_depth - 0.5 * c.box2d_depth);

  // Box2D's contact along the face against our point, as for the pairs: a thin face contact
  // (two points spanning at least half of |P1P2|) must hold our point on its segment, up to the
  // end pieces (2 d + 5 % of the segment, see kPointOvershootSlab).
  c.thin = c.chord_length > 0 && c.box2d_depth <= kThinRatio * c.chord_length;
  double low = b.tangent.dot(c.box2d_point[0]), high = low;
  if (c.box2d_points == 2) {
    low = std::min(low, b.tangent.dot(c.box2d_point[1]));
    high = std::max(high, b.tangent.dot(c.box2d_point[1]));
  }
  c.segment_length = high - low;
  const double along = b.tangent.dot(c.contact.point);
  c.face_contact = c.thin && c.box2d_points == 2 && c.segment_length >= 0.5 * c.chord_length;
  if (c.face_contact) {
    c.point_overshoot = std::max({0.0, low - along, along - high});
    c.point_inside = c.point_overshoot <= kPointOvershootSlab * c.box2d_depth + kPointSegmentSlack * c.segment_length;
  } else if (c.box2d_points == 1 && c.chord_length > 0) {
    c.point_tangent_offset = std::abs(along - low) / c.chord_length;
  }
  return c;
}

// Depth of the lowest vertex below the surface: a mixture of gaps, near touching, small and
// large overlaps, and polygons wholly inside the plate (extent: the polygon's height along n).
double random_plate_depth(Random& random, double extent) {
  const double r = random.uniform();
  if (r < 0.15) return -0.1 * random.uniform();  // clear
  if (r < 0.25) {                                // near touching: +-1e-7 .. 1e-3
    const double sign = random.uniform() < 0.5 ? -1 : 1;
    return sign * std::pow(10.0, -7 + 4 * random.uniform());
  }
  if (r < 0.75) return 0.03 * random.uniform();  // small
  return 1.2 * extent * random.uniform();        // large, some wholly inside
}

struct PlateAccumulator {
  PlateCheckReport report;
  std::vector<double> angle, depth, vertex, point_height, chord, half_depth, overshoot, tangent_offset;
  std::vector<std::pair<double, PlateComparison>> worst;

  void keep(double score, const PlateComparison& c) {
    constexpr size_t kKept = 5;
    if (worst.size() == kKept && score <= worst.back().first) return;
    worst.emplace_back(score, c);
    std::sort(worst.begin(), worst.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
    if (worst.size() > kKept) worst.pop_back();
  }

  void add(const PlateComparison& c) {
    PlateCheckReport& r = report;
    ++r.compared;
    if (c.borderline) {
      ++r.borderline;
      return;
    }
    if (!c.agree) {
      ++r.disagree;
      keep(INFINITY, c);
      return;
    }
    if (!c.ours_contact) {
      ++r.both_clear;
      return;
    }
    ++r.both_contact;
    if (!c.box2d_face_box) ++r.reference_on_polygon;
    (c.box2d_points == 1 ? r.one_point : r.two_points) += 1;
    angle.push_back(c.angle);
    depth.push_back(c.depth_difference);
    vertex.push_back(c.vertex_error);
    if (c.angle > kPlateAngleSlack) ++r.angle_over;
    if (c.depth_difference > kPlateFloatLength) ++r.depth_over;
    if (c.vertex_error > kPlateFloatLength) ++r.vertex_over;
    if (c.count_mismatch) ++r.count_mismatch;
    if (c.box2d_dropped_vertex) ++r.box2d_dropped_vertex;
    double score = std::max(
        {c.angle / kPlateAngleSlack, c.depth_difference / kPlateFloatLength, c.vertex_error / kPlateFloatLength});
    if (c.crossings != 2) {
      ++r.contained;
      keep(score, c);
      return;
    }
    point_height.push_back(c.point_height);
    if (c.point_height > kPlatePointOffFace) ++r.point_off_face;
    score = std::max(score, c.point_height / kPlatePointOffFace);
    chord.push_back(c.chord_error);
    if (!(c.chord_error <= 1)) ++r.chord_over;
    score = std::max(score, c.chord_error);
    if (c.submerged == 1) {
      half_depth.push_back(c.half_depth_error);
      if (c.half_depth_error > kPlateFloatLength) ++r.half_depth_over;
    }
    if (c.thin) ++r.thin;
    if (c.face_contact) {
      ++r.face_contacts;
      (c.point_inside ? r.point_inside : r.point_outside) += 1;
      overshoot.push_back(c.point_overshoot / c.box2d_depth);
      if (!c.point_inside) score = INFINITY;
    } else if (c.box2d_points == 1) {
      tangent_offset.push_back(c.point_tangent_offset);
    }
    keep(score, c);
  }

  void violation(const char* format, double a) {
    char line[256];
    std::snprintf(line, sizeof line, format, a);
    report.violations.push_back(line);
  }

  PlateCheckReport finish() {
    PlateCheckReport& r = report;
    r.angle = distribution(angle);
    r.depth_difference = distribution(depth);
    r.vertex_error = distribution(vertex);
    r.point_height = distribution(point_height);
    r.chord_error = distribution(chord);
    r.half_depth_error = distribution(half_depth);
    r.point_overshoot = distribution(overshoot);
    r.point_tangent_offset = distribution(tangent_offset);
    for (auto& entry : worst) r.worst.push_back(entry.second);
    if (r.disagree > 0) violation("plate: %.0f polygons outside the borderline band disagree on contact", r.disagree);
    if (r.angle_over > 0) violation("plate: %.0f contacts have normals more than 1e-5 rad from Box2D's", r.angle_over);
    if (r.depth_over > 0)
      violation("plate: %.0f contacts have a deepest vertex more than 1e-5 from Box2D's depth", r.depth_over);
    if (r.vertex_over > 0)
      violation("plate: %.0f contacts have a Box2D point that is not a submerged vertex of ours", r.vertex_over);
    if (r.count_mismatch > 0)
      violation("plate: %.0f contacts have more Box2D points than submerged vertices", r.count_mismatch);
    if (r.point_off_face > 0) violation("plate: %.0f contacts have our force point off Box2D's face", r.point_off_face);
    if (r.chord_over > 0)
      violation("plate: %.0f contacts have our force point off the midpoint of Box2D's chord", r.chord_over);
    if (r.half_depth_over > 0)
      violation("plate: %.0f vertex contacts have A/|P1P2| off half Box2D's depth", r.half_depth_over);
    if (r.point_outside > 0)
      violation("plate: %.0f thin face contacts have our force point off Box2D's segment", r.point_outside);
    if (r.one_point == 0 || r.face_contacts == 0 || r.contained == 0)
      violation("plate: too few contacts of some kind were compared (%.0f)", r.both_contact);
    return r;
  }
};

}  // namespace

PlateCheckReport run_plate_check(const PlateCheckOptions& options) {
  PlateAccumulator accumulator;
  PlateCheckReport& r = accumulator.report;
  Random random(options.seed + 0x9e3779b97f4a7c15ULL);  // not the pairs' sequence

  // Places a polygon (centroid at the origin) on a plate at a random angle: the face's centre
  // within kPlateOffset of the polygon along the surface, the lowest vertex at a random depth.
  auto place = [&](const Polygon& local, PlateComparison::Source source, int index) {
    const double angle = 2 * M_PI * random.uniform();
    const Vec2 normal(-std::sin(angle), std::cos(angle)), tangent(normal.y(), -normal.x());
    double lowest = INFINITY, highest = -INFINITY;
    for (const Vec2& v : local) lowest = std::min(lowest, normal.dot(v)), highest = std::max(highest, normal.dot(v));
    const double depth = random_plate_depth(random, highest - lowest);
    const double offset = kPlateOffset * (2 * random.uniform() - 1);
    const BoxPlate b = box_plate(-offset * tangent + (lowest + depth) * normal, angle);
    const Polygon polygon = to_float_values(local);
    b2PolygonShape shape;
    if (!make_box2d_polygon(polygon, &shape)) {
      ++r.skipped;
      return;
    }
    PlateComparison c = compare_plate(polygon, shape, b, options.hook);
    c.source = source;
    c.index = index;
    accumulator.add(c);
  };

  for (int k = 0; k < options.random_polygons; ++k) {
    ++r.random_polygons;
    place(random_convex(random, 0.6 + 0.8 * random.uniform()), PlateComparison::Source::kRandom, k);
  }
  if (options.lattice_diameter > 0) {
    LatticeDef lattice;
    lattice.seed = options.seed;
    lattice.diameter = options.lattice_diameter;
    const Model model = build_model(build_lattice(lattice), 5.0, 5e9, kY, lattice.cell);
    for (int k = 0; k < model.polygon_count; ++k) {
      ++r.lattice_polygons;
      if (model.vertex_count(k) > b2_maxPolygonVertices) {
        ++r.skipped;
        continue;
      }
      Polygon local;
      for (int v = model.vertex_begin[k]; v < model.vertex_begin[k + 1]; ++v)
        local.push_back(model.local_vertices[v] / lattice.cell);
      place(local, PlateComparison::Source::kLattice, k);
    }
  }
  return accumulator.finish();
}

// ---------------------------------------------------------------- plate check (dynamic)

namespace {

// The plate's surface is tilted by 20 degrees (normal (-sin, cos)); the polygon starts 1e-3 cm
// above it and arrives at `speed`, `incidence` from the normal, along +tangent.
constexpr double kDropTilt = 20 * M_PI / 180;
// Tangential velocity change / speed allowed (frictionless): ours, the force is f * normal and
// rounding leaves ~1e-16 f along the tangent per step; Box2D's, its float normal (~1e-7 rad) times
// a normal impulse of ~2 speed, and its float velocities.
constexpr double kOursTangentialDrift = 1e-12;
constexpr double kBox2dTangentialDrift = 1e-5;

struct DropSetup {
  std::string name;
  Polygon polygon;  // cm, world frame, CCW
  Vec2 velocity;    // cm/s
};

// Ours: the polygon alone (no beams) above the plate, integrated until 100 steps after it left.
void drop_ours(const DropSetup& setup, const Plate& plate, DropComparison* out) {
  Tessellation t;
  t.cells = {setup.polygon};
  t.cell_x = {0};
  t.cell_y = {0};
  t.on_boundary = {1};
  PhysicsDef def;
  def.dt = kOursStep;
  def.beams_enabled = false;
  def.breaking_enabled = false;
  World world(build_model(t, kDensity, 5e9, kY, 1.0), def);
  world.set_plate(plate);
  world.set_velocity(0, setup.velocity, 0);
  world.initialize();
  bool touched = false;
  int clear_steps = 0, contact_steps = 0;
  for (int s = 0; s < 2000000 && clear_steps < 100; ++s) {
    world.step();
    if (world.plate_contact_count() > 0) {
      touched = true;
      clear_steps = 0;
      ++contact_steps;
    } else if (touched) {
      ++clear_steps;
    }
  }
  out->ours_separated = touched && clear_steps >= 100;
  out->contact_time = contact_steps * kOursStep;
  out->ours_velocity = world.velocity(0);
  out->ours_spin = world.angular_velocity(0);
  out->ours_normal_ratio = -out->ours_velocity.dot(plate.normal) / setup.velocity.dot(plate.normal);
}

// Box2D: a static 16 x 8 cm box whose top face is the plate's surface, the polygon dynamic,
// friction 0, the given restitution at every approach speed, no sleeping.
void drop_box2d(const DropSetup& setup, const Plate& plate, double restitution, DropComparison* out) {
  b2World world(b2Vec2(0.0f, 0.0f));
  world.SetAllowSleeping(false);
  b2BodyDef ground_def;
  ground_def.position.Set(static_cast<float>(plate.point.x()), static_cast<float>(plate.point.y()));
  ground_def.angle = static_cast<float>(std::atan2(-plate.normal.x(), plate.normal.y()));
  b2Body* ground = world.CreateBody(&ground_def);
  b2PolygonShape box;
  box.SetAsBox(static_cast<float>(kBoxHalfWidth), static_cast<float>(kBoxHalfHeight),
               b2Vec2(0.0f, -static_cast<float>(kBoxHalfHeight)), 0.0f);
  box.m_radius = 0.0f;
  b2FixtureDef ground_fixture;
  ground_fixture.shape = &box;
  ground_fixture.friction = 0.0f;
  ground_fixture.restitution = static_cast<float>(restitution);
  ground_fixture.restitutionThreshold = 0.0f;
  ground->CreateFixture(&ground_fixture);

  const PolygonProperties p = polygon_properties(setup.polygon, kDensity, kThickness);
  b2BodyDef body_def;
  body_def.type = b2_dynamicBody;
  body_def.position.Set(static_cast<float>(p.centroid.x()), static_cast<float>(p.centroid.y()));
  b2Body* body = world.CreateBody(&body_def);
  b2Vec2 vertices[b2_maxPolygonVertices];
  const int n = static_cast<int>(setup.polygon.size());
  for (int v = 0; v < n; ++v) {
    const Vec2 local = setup.polygon[v] - p.centroid;
    vertices[v].Set(static_cast<float>(local.x()), static_cast<float>(local.y()));
  }
  b2PolygonShape shape;
  shape.Set(vertices, n);
  shape.m_radius = 0.0f;
  b2FixtureDef fixture;
  fixture.shape = &shape;
  fixture.density = static_cast<float>(kDensity * kThickness);
  fixture.friction = 0.0f;
  fixture.restitution = static_cast<float>(restitution);
  fixture.restitutionThreshold = 0.0f;
  body->CreateFixture(&fixture);
  body->SetLinearVelocity(b2Vec2(static_cast<float>(setup.velocity.x()), static_cast<float>(setup.velocity.y())));
  bool touched = false;
  int clear_steps = 0;
  for (int s = 0; s < 100000 && clear_steps < 100; ++s) {
    world.Step(static_cast<float>(kBox2dStep), kBox2dVelocityIterations, kBox2dPositionIterations);
    bool touching = false;
    for (b2Contact* c = world.GetContactList(); c; c = c->GetNext()) touching = touching || c->IsTouching();
    if (touching) {
      touched = true;
      clear_steps = 0;
    } else if (touched) {
      ++clear_steps;
    }
  }
  out->box2d_separated = touched && clear_steps >= 100;
  const b2Vec2 v = body->GetLinearVelocity();
  out->box2d_velocity = Vec2(v.x, v.y);
  out->box2d_spin = body->GetAngularVelocity();
}

// A polygon in the plate's frame (x along the surface, y along the normal) to the world.
Polygon to_plate_frame(const Polygon& p, const Plate& plate) {
  const Vec2 tangent(plate.normal.y(), -plate.normal.x());
  Polygon out;
  for (const Vec2& v : p) out.push_back(plate.point + v.x() * tangent + v.y() * plate.normal);
  return out;
}

std::vector<DropSetup> drop_setups(double speed, const Plate& plate) {
  const Vec2 tangent(plate.normal.y(), -plate.normal.x());
  const double gap = 1e-3;  // cm
  auto arriving = [&](double incidence) {
    return speed * (std::sin(incidence) * tangent - std::cos(incidence) * plate.normal);
  };
  std::vector<DropSetup> setups;
  // Flat: a 1 x 0.6 cm block falls on its long side, at normal incidence and at 45 degrees.
  const Polygon block = to_plate_frame(rectangle(-0.5, gap, 0.5, 0.6 + gap), plate);
  setups.push_back({"flat, normal", block, arriving(0)});
  setups.push_back({"flat, 45 deg", block, arriving(M_PI / 4)});
  // Corner first: a 0.8 cm square turned by 30 degrees arrives at 30 degrees from the normal and
  // spins off the plate.
  const double angle = 30 * M_PI / 180, c = std::cos(angle), s = std::sin(angle);
  Polygon turned = rectangle(-0.4, -0.4, 0.4, 0.4);
  for (Vec2& v : turned) v = rotate(v, c, s);
  double lowest = INFINITY;
  for (const Vec2& v : turned) lowest = std::min(lowest, v.y());
  turned = translated(turned, Vec2(0, gap - lowest));
  setups.push_back({"corner, 30 deg", to_plate_frame(turned, plate), arriving(M_PI / 6)});
  return setups;
}

}  // namespace

PlateDynamicReport run_plate_dynamic_check() {
  PlateDynamicReport report;
  char line[256];
  Plate plate;
  plate.point = Vec2(0.3, -0.2);  // cm
  plate.normal = Vec2(-std::sin(kDropTilt), std::cos(kDropTilt));
  const Vec2 tangent(plate.normal.y(), -plate.normal.x());
  for (double speed : kSpeeds) {
    const std::vector<DropSetup> setups = drop_setups(speed, plate);
    // Our coefficient of restitution, from the flat drop at normal incidence; Box2D's is set to it.
    DropComparison flat;
    drop_ours(setups[0], plate, &flat);
    const double restitution = flat.ours_normal_ratio;
    const double tolerance = kDirectionTolerance * std::pow(speed / kReferenceSpeed, 2.0 / 3.0);
    for (const DropSetup& setup : setups) {
      DropComparison d;
      d.name = setup.name;
      d.speed = speed;
      d.angle_tolerance = tolerance;
      d.restitution = restitution;
      drop_ours(setup, plate, &d);
      drop_box2d(setup, plate, restitution, &d);
      d.direction_angle = angle_between(d.ours_velocity, d.box2d_velocity);
      d.ours_tangential_change = std::abs((d.ours_velocity - setup.velocity).dot(tangent)) / speed;
      d.box2d_tangential_change = std::abs((d.box2d_velocity - setup.velocity).dot(tangent)) / speed;
      if (!(d.direction_angle <= tolerance)) {
        std::snprintf(line, sizeof line,
                      "plate drop %s at %.0f cm/s: velocity directions differ by %.3f deg (bound %.2f)", d.name.c_str(),
                      speed, d.direction_angle * 180 / M_PI, tolerance * 180 / M_PI);
        report.violations.push_back(line);
      }
      // Frictionless: the tangential velocity is kept. Ours: the force is f * normal, ~1e-16 f
      // along the tangent per step (rounding); Box2D's: its float normal (~1e-7 rad) times the
      // normal impulse (~2 speed), and its float state.
      if (!(d.ours_tangential_change <= kOursTangentialDrift) ||
          !(d.box2d_tangential_change <= kBox2dTangentialDrift)) {
        std::snprintf(line, sizeof line,
                      "plate drop %s at %.0f cm/s: tangential velocity changed (ours %.1e, Box2D %.1e)", d.name.c_str(),
                      speed, d.ours_tangential_change, d.box2d_tangential_change);
        report.violations.push_back(line);
      }
      if (!d.ours_separated || !d.box2d_separated) {
        std::snprintf(line, sizeof line, "plate drop %s at %.0f cm/s: the polygon did not leave the plate",
                      d.name.c_str(), speed);
        report.violations.push_back(line);
      }
      report.drops.push_back(d);
    }
  }
  return report;
}

// ---------------------------------------------------------------- printing and the command

namespace {

void print_polygon(std::FILE* out, const char* name, const Polygon& p) {
  std::fprintf(out, "      %s:", name);
  for (const Vec2& v : p) std::fprintf(out, " (%.9g, %.9g)", v.x(), v.y());
  std::fprintf(out, "\n");
}

void print_pair(std::FILE* out, const PairComparison& c) {
  char name[64];
  if (c.source == PairComparison::Source::kRandom)
    std::snprintf(name, sizeof name, "random pair %d", c.index);
  else
    std::snprintf(name, sizeof name, "lattice %s %d-%d", c.shared_side ? "neighbours" : "pair", c.index, c.index_b);
  std::fprintf(out,
               "    %s: ours %s (%d crossings, A/|P1P2| %.3e, |P1P2| %.3e); Box2D %d points (depth %.3e, "
               "slab %.3e, reference face on %s)\n",
               name, c.ours_overlap ? "overlap" : "clear", c.crossings, c.ours_depth, c.chord_length, c.box2d_points,
               c.box2d_depth, c.slab_depth, c.box2d_face_a ? "a" : "b");
  if (c.small)
    std::fprintf(out,
                 "      angle %.3e rad (bound %.3e), depth error %+.3f (expected %.3e), segment %.3e, force point "
                 "overshoot %.3e offset %.3e, Box2D point off overlap %.2e\n",
                 c.angle, c.angle_bound, c.depth_error, c.depth_expected, c.segment_length, c.point_overshoot,
                 c.point_offset, c.box2d_point_distance);
  std::fprintf(out, "      ours: normal (%.6f, %.6f) point (%.6f, %.6f); Box2D: normal (%.6f, %.6f)",
               c.contact.normal.x(), c.contact.normal.y(), c.contact.point.x(), c.contact.point.y(), c.box2d_normal.x(),
               c.box2d_normal.y());
  for (int k = 0; k < c.box2d_points; ++k)
    std::fprintf(out, " point (%.6f, %.6f) separation %.3e", c.box2d_point[k].x(), c.box2d_point[k].y(),
                 c.box2d_separation[k]);
  std::fprintf(out, "\n");
  print_polygon(out, "a", c.a);
  print_polygon(out, "b", c.b);
}

void print_distribution(std::FILE* out, const char* name, const Distribution& d, double scale) {
  std::fprintf(out, "  %-40s %6d %11.3e %11.3e %11.3e\n", name, d.count, d.median * scale, d.p95 * scale,
               d.max * scale);
}

}  // namespace

void print_static_report(std::FILE* out, const StaticCheckReport& r, bool verbose) {
  const double deg = 180 / M_PI;
  std::fprintf(out, "static check: b2CollidePolygons vs compute_contact\n");
  std::fprintf(out,
               "  random pairs %d; lattice: %d polygons (%d over 8 vertices, %d changed by Box2D's welding), "
               "%d candidate pairs; skipped pairs %d\n",
               r.random_pairs, r.lattice_polygons, r.skipped_polygons_over_8, r.skipped_polygons_welded,
               r.lattice_candidate_pairs, r.skipped_pairs);
  std::fprintf(out,
               "  compared %d: both overlap %d, both clear %d, borderline %d, disagree %d (of which Box2D's manifold "
               "is empty while b2Distance finds overlap: %d)\n",
               r.compared, r.both_overlap, r.both_clear, r.borderline, r.disagree, r.box2d_missed);
  std::fprintf(out, "  overlap agreement outside the borderline band: %.6f\n", r.agreement);
  std::fprintf(out, "  small overlaps %d (Box2D one point %d, two points %d; lattice neighbours %d; thin %d)\n",
               r.small, r.small_one_point, r.small_two_points, r.lattice_neighbours, r.thin);
  std::fprintf(out, "  %-40s %6s %11s %11s %11s\n", "", "n", "median", "95th", "max");
  print_distribution(out, "normal angle, small (deg)", r.angle_all, deg);
  print_distribution(out, "normal angle, one point (deg)", r.angle_one_point, deg);
  print_distribution(out, "normal angle, two points (deg)", r.angle_two_points, deg);
  print_distribution(out, "normal angle, lattice neighbours (deg)", r.angle_lattice, deg);
  print_distribution(out, "normal line angle / asin(d/|P1P2|)", r.angle_to_bound, 1);
  print_distribution(out, "A/|P1P2| / Box2D deepest, one point", r.depth_ratio_one_point, 1);
  print_distribution(out, "A/|P1P2| / Box2D deepest, two points", r.depth_ratio_two_points, 1);
  print_distribution(out, "|depth error|, thin", r.depth_error_thin, 1);
  print_distribution(out, "|depth error|, thin lattice neighbours", r.depth_error_lattice, 1);
  print_distribution(out, "face contacts: point overshoot / d", r.point_overshoot, 1);
  print_distribution(out, "vertex contacts: point offset / |P1P2|", r.point_tangent_offset, 1);
  std::fprintf(out, "  force point on Box2D's segment (thin face contacts): %d of %d (%.4f)\n", r.point_inside,
               r.face_contacts, r.face_contacts ? static_cast<double>(r.point_inside) / r.face_contacts : 1.0);
  std::fprintf(out, "  large overlaps %d, normals over 90 deg apart %d (not asserted)\n", r.large,
               r.opposite_normals_large);
  std::fprintf(
      out, "  over bounds: angle %d, opposite thin %d, lattice depth %d, force point %d, Box2D point off overlap %d\n",
      r.angle_over_bound, r.opposite_normals_thin, r.depth_lattice_over_bound, r.point_outside,
      r.box2d_point_off_overlap);
  if (verbose && !r.worst.empty()) {
    std::fprintf(
        out,
        "  worst cases (disagreements; then normal angle / bound, lattice neighbours' normal angle, depth error, "
        "force point):\n");
    for (const PairComparison& c : r.worst) print_pair(out, c);
  }
  for (const std::string& v : r.violations) std::fprintf(out, "  BOUND BROKEN: %s\n", v.c_str());
}

void print_dynamic_report(std::FILE* out, const DynamicCheckReport& r) {
  std::fprintf(out,
               "dynamic check: World (dt %.0e s) vs b2World (dt %.0e s, %d velocity iterations), friction 0, "
               "Box2D's restitution = ours measured head-on\n",
               kOursStep, kBox2dStep, kBox2dVelocityIterations);
  for (const CollisionComparison& c : r.collisions) {
    std::fprintf(out,
                 "  %s at %.0f cm/s: restitution %.6f, our contact lasts %.2e s, kinetic energy after/before: "
                 "ours %.6f, Box2D %.6f\n",
                 c.name.c_str(), c.speed, c.restitution, c.contact_time, c.ours_energy_ratio, c.box2d_energy_ratio);
    for (int k = 0; k < 2; ++k)
      std::fprintf(out,
                   "    polygon %d: ours v (%9.4f, %9.4f) w %9.4f   Box2D v (%9.4f, %9.4f) w %9.4f   "
                   "direction %.4f deg (bound %.2f)\n",
                   k, c.ours_velocity[k].x(), c.ours_velocity[k].y(), c.ours_spin[k], c.box2d_velocity[k].x(),
                   c.box2d_velocity[k].y(), c.box2d_spin[k], c.direction_angle[k] * 180 / M_PI,
                   c.angle_tolerance * 180 / M_PI);
  }
  for (const std::string& v : r.violations) std::fprintf(out, "  BOUND BROKEN: %s\n", v.c_str());
}

void print_plate_report(std::FILE* out, const PlateCheckReport& r, bool verbose) {
  const double deg = 180 / M_PI;
  std::fprintf(out, "plate check: b2CollidePolygons(box, polygon) vs compute_plate_contact\n");
  std::fprintf(out, "  random polygons %d, lattice cells %d, skipped %d (Box2D cannot take them)\n", r.random_polygons,
               r.lattice_polygons, r.skipped);
  std::fprintf(out, "  compared %d: both contact %d, both clear %d, borderline %d, disagree %d\n", r.compared,
               r.both_contact, r.both_clear, r.borderline, r.disagree);
  std::fprintf(out,
               "  contacts: Box2D one point %d, two points %d; wholly inside %d; thin %d, thin face contacts %d; "
               "Box2D's reference face on the polygon %d\n",
               r.one_point, r.two_points, r.contained, r.thin, r.face_contacts, r.reference_on_polygon);
  std::fprintf(out, "  %-40s %6s %11s %11s %11s\n", "", "n", "median", "95th", "max");
  print_distribution(out, "normal angle (deg)", r.angle, deg);
  print_distribution(out, "|deepest vertex - Box2D depth|", r.depth_difference, 1);
  print_distribution(out, "Box2D points vs our vertices", r.vertex_error, 1);
  print_distribution(out, "our point off Box2D's face", r.point_height, 1);
  print_distribution(out, "point vs Box2D chord / allowance", r.chord_error, 1);
  print_distribution(out, "|A/|P1P2| - depth/2|, one vertex in", r.half_depth_error, 1);
  print_distribution(out, "face contacts: point overshoot / d", r.point_overshoot, 1);
  print_distribution(out, "one point: point offset / |P1P2|", r.point_tangent_offset, 1);
  std::fprintf(out, "  force point on Box2D's segment (thin face contacts): %d of %d\n", r.point_inside,
               r.face_contacts);
  std::fprintf(out, "  Box2D keeps one of two or more submerged vertices (its incident edge rises out): %d\n",
               r.box2d_dropped_vertex);
  std::fprintf(out,
               "  over bounds: angle %d, depth %d, Box2D point %d, point count %d, point off face %d, chord %d, "
               "half depth %d, segment %d\n",
               r.angle_over, r.depth_over, r.vertex_over, r.count_mismatch, r.point_off_face, r.chord_over,
               r.half_depth_over, r.point_outside);
  if (verbose && !r.worst.empty()) {
    std::fprintf(out, "  worst cases (disagreements, then the largest deviation relative to its bound):\n");
    for (const PlateComparison& c : r.worst) {
      std::fprintf(out,
                   "    %s %d: ours %s (%d crossings, %d vertices in, deepest %.3e, |P1P2| %.3e); Box2D %d points "
                   "(depth %.3e, reference face on the %s)\n",
                   c.source == PlateComparison::Source::kRandom ? "random polygon" : "lattice cell", c.index,
                   c.ours_contact ? "contact" : "clear", c.crossings, c.submerged, c.ours_depth, c.chord_length,
                   c.box2d_points, c.box2d_depth, c.box2d_face_box ? "box" : "polygon");
      std::fprintf(out,
                   "      plate point (%.9g, %.9g) normal (%.9f, %.9f); ours: point (%.6f, %.6f); Box2D: normal "
                   "(%.9f, %.9f)",
                   c.plate.point.x(), c.plate.point.y(), c.plate.normal.x(), c.plate.normal.y(), c.contact.point.x(),
                   c.contact.point.y(), c.box2d_normal.x(), c.box2d_normal.y());
      for (int k = 0; k < c.box2d_points; ++k)
        std::fprintf(out, " point (%.6f, %.6f) separation %.3e", c.box2d_point[k].x(), c.box2d_point[k].y(),
                     c.box2d_separation[k]);
      std::fprintf(out, "\n");
      print_polygon(out, "polygon", c.polygon);
    }
  }
  for (const std::string& v : r.violations) std::fprintf(out, "  BOUND BROKEN: %s\n", v.c_str());
}

void print_plate_dynamic_report(std::FILE* out, const PlateDynamicReport& r) {
  std::fprintf(out,
               "plate drops: World (dt %.0e s) vs b2World with a static box (dt %.0e s), friction 0, plate tilted "
               "by %.0f deg, Box2D's restitution = ours measured flat at normal incidence\n",
               kOursStep, kBox2dStep, kDropTilt * 180 / M_PI);
  for (const DropComparison& d : r.drops)
    std::fprintf(out,
                 "  %s at %.0f cm/s: restitution %.6f, our contact lasts %.2e s; ours v (%9.4f, %9.4f) w %9.4f, "
                 "Box2D v (%9.4f, %9.4f) w %9.4f; direction %.4f deg (bound %.2f); tangential change ours %.1e, "
                 "Box2D %.1e\n",
                 d.name.c_str(), d.speed, d.restitution, d.contact_time, d.ours_velocity.x(), d.ours_velocity.y(),
                 d.ours_spin, d.box2d_velocity.x(), d.box2d_velocity.y(), d.box2d_spin, d.direction_angle * 180 / M_PI,
                 d.angle_tolerance * 180 / M_PI, d.ours_tangential_change, d.box2d_tangential_change);
  for (const std::string& v : r.violations) std::fprintf(out, "  BOUND BROKEN: %s\n", v.c_str());
}

int check_contacts_command(const CheckContactsArgs& args) {
  StaticCheckOptions options;
  options.random_pairs = args.pairs;
  options.seed = args.seed;
  options.lattice_diameter = args.lattice_diameter;
  options.compression = args.compression;
  const StaticCheckReport report = run_static_check(options);
  print_static_report(stdout, report, args.verbose);
  bool passed = report.passed();
  if (args.dynamic) {
    const DynamicCheckReport dynamic = run_dynamic_check();
    print_dynamic_report(stdout, dynamic);
    passed = passed && dynamic.passed();
  }
  PlateCheckOptions plate_options;
  plate_options.random_polygons = args.plate_polygons;
  plate_options.seed = args.seed;
  plate_options.lattice_diameter = args.lattice_diameter;
  const PlateCheckReport plate = run_plate_check(plate_options);
  print_plate_report(stdout, plate, args.verbose);
  passed = passed && plate.passed();
  if (args.dynamic) {
    const PlateDynamicReport drops = run_plate_dynamic_check();
    print_plate_dynamic_report(stdout, drops);
    passed = passed && drops.passed();
  }
  std::printf("%s\n", passed ? "check-contacts: all bounds hold" : "check-contacts: FAILED");
  return passed ? 0 : 1;
}

}  // namespace fragsim
