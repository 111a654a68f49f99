// SPDX-License-Identifier: GPL-3.0-or-later
// Exact intersection of two convex polygons, with the boundary crossings the contact force needs.
// docs/model.md#contacts.
//
// Sutherland-Hodgman clipping of A by the edge lines of B, where every output vertex carries a
// tag saying which polygon's boundary the segment starting at it lies on. A "crossing" is a
// vertex where the boundary of the overlap switches from A's boundary to B's or back; two
// crossings P1, P2 give the paper's contact line.
#pragma once

#include <cmath>

#include "sim/vec2.h"

namespace fragsim {

// Largest polygon the clipper accepts (vertices). Voronoi cells of the lattice have <= ~12.
inline constexpr int kMaxPolygonVertices = 32;

struct ConvexOverlap {
  double area = 0;                      // cm^2, area of A intersect B (0 when they only touch)
  Vec2 centroid = Vec2::Zero();         // cm, centroid of the overlap (valid when area > 0)
  int crossing_count = 0;               // boundary switches between A and B around the overlap
  Vec2 first_crossing = Vec2::Zero();   // P1: start of the first A-portion of the boundary
  Vec2 second_crossing = Vec2::Zero();  // P2: its end (with 2 crossings: the contact line P1P2)
  Vec2 chord_sum = Vec2::Zero();        // sum over A-portions of (end - start), counter-clockwise
  // Gradient of the area with respect to a rigid motion of B (valid when area > 0): over the
  // overlap boundary that lies on B's boundary, the sum of outward normal times length (d area /
  // d translation of B) and the sum of cross(x - centroid, normal) ds (d area / d rotation of B
  // about the overlap centroid). For A the translation gradient is minus b_normal_sum.
  Vec2 b_normal_sum = Vec2::Zero();
  double b_moment = 0;
};

// Intersects convex counter-clockwise polygons a (na vertices) and b (nb vertices).
// Returns false (and area 0) when they do not overlap with positive area: disjoint, or touching
// along a side or at a point. Overlaps with area <= area_tolerance are treated as touching.
// first_edge: the edge of b to clip by first (the one facing a makes the rest cheaper); any
// choice gives the same overlap up to round-off.
// area_gradient: also fill b_normal_sum and b_moment (the potential contact law needs them); they
// are filled whenever there are more than two crossings, where both laws use them.
// first_edge_reach: edge_reach(b, nb, first_edge) below, when the caller keeps it (it does not
// change as b moves rigidly, so it can come from b's body frame); NaN: computed here. It must be
// that value up to round-off: it is trusted, and a larger one can skip an edge that cuts, giving
// a wrong overlap. It decides whether the thin-overlap shortcut holds (clip.cpp).
bool convex_overlap(const Vec2* a, int na, const Vec2* b, int nb, ConvexOverlap* out, double area_tolerance = 0,
                    int first_edge = 0, bool area_gradient = false, double first_edge_reach = NAN);

// The least depth past edge k's line, cross(b[k+1] - b[k], v - b[k]), of b's vertices other than
// that edge's two (INFINITY when there is none).
double edge_reach(const Vec2* b, int nb, int k);

// Area of the intersection only (same algorithm), for tests and tools.
double convex_overlap_area(const Vec2* a, int na, const Vec2* b, int nb);

// Intersection polygon itself, counter-clockwise, written to out (capacity kMaxPolygonVertices*2+2).
// Returns the number of vertices (0 when empty). Used for clipping cells to a boundary.
int convex_intersection(const Vec2* a, int na, const Vec2* b, int nb, Vec2* out);

}  // namespace fragsim
