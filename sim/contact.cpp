// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/contact.h"

#include <algorithm>
#include <cmath>

#include "sim/separation_lanes.h"

namespace fragsim {

namespace {

// The edge of `edges` whose outward normal points most towards `towards`.
int facing(const Vec2* edges, int ne, const Vec2& towards) {
  int best = 0;
  double best_dot = -INFINITY;
  for (int k = 0; k < ne; ++k) {
    const Vec2 d = edges[(k + 1) % ne] - edges[k];
    const double dot = d.y() * towards.x() - d.x() * towards.y();  // outward normal (d.y, -d.x) . towards
    if (dot > best_dot) best_dot = dot, best = k;
  }
  return best;
}

// True when all of `points` lie on the outer side of edge k's line, up to `depth`.
bool outside_edge(const Vec2* edges, int ne, int k, const Vec2* points, int np, double depth) {
  const Vec2 e0 = edges[k];
  const Vec2 d = edges[(k + 1) % ne] - e0;
  const double limit = depth * d.norm();  // cross(d, p - e0) = |d| * (depth inside the line)
  for (int v = 0; v < np; ++v)
    if (cross(d, points[v] - e0) > limit) return false;
  return true;
}

}  // namespace

int separated_scalar(const Vec2* a, int na, const Vec2& ca, const Vec2* b, int nb, const Vec2& cb, double depth,
                     int* b_facing) {
  *b_facing = facing(b, nb, ca - cb);
  if (outside_edge(b, nb, *b_facing, a, na, depth)) return 1;
  return outside_edge(a, na, facing(a, na, cb - ca), b, nb, depth) ? 1 : 0;
}

bool compute_contact(const Vec2* a, int na, const Vec2& ca, double ra, const Vec2* b, int nb, const Vec2& cb, double rb,
                     double min_area, double Y, Contact* out, int facing_edge, ContactLaw law, double shared_side,
                     double facing_edge_reach) {
  *out = Contact{};
  int first_edge = facing_edge;
  double first_edge_reach = facing_edge_reach;
  if (first_edge < 0) {
    // Early out for separated and touching pairs: if one polygon lies outside an edge line of
    // the other, except for a strip of depth 1e-12 sqrt(min_area), the overlap is at most that
    // strip, ~2.5e-12 min_area, far below the clipper's touching tolerance: the full clip would
    // also report no contact. The edges tried are those facing the other polygon.
    const double depth = kTouchingDepthFraction * std::sqrt(min_area);
    first_edge_reach = NAN;
    // With each polygon's vertices in vector lanes (separation_lanes.h), or one by one.
    int separated = separated_lanes(a, na, ca, b, nb, cb, depth, &first_edge);
    if (separated < 0) separated = separated_scalar(a, na, ca, b, nb, cb, depth, &first_edge);
    if (separated) return false;
  }
  ConvexOverlap overlap;
  if (!convex_overlap(a, na, b, nb, &overlap, kTouchingAreaFraction * min_area, first_edge,
                      law == ContactLaw::kPotential, first_edge_reach))
    return false;
  contact_from_overlap(overlap, ca, ra, cb, rb, Y, out, law, shared_side);
  return true;
}

void contact_from_overlap(const ConvexOverlap& overlap, const Vec2& ca, double ra, const Vec2& cb, double rb, double Y,
                          Contact* out, ContactLaw law, double shared_side) {
  *out = Contact{};
  const double inverse_length = 0.5 * (1.0 / ra + 1.0 / rb);  // 1/L_c
  const Vec2 centre_line = cb - ca;
  if (law == ContactLaw::kPotential && overlap.crossing_count >= 2) {
    const double gradient_length = overlap.b_normal_sum.norm();  // |d A / d x_b|: the contact line's length
    if (gradient_length > 1e-12 * (ra + rb)) {
      // V = k A^2 / 2 with k = Y / (L_c h), h fixed for the pair: the force on b is
      // -k A dA/dx_b, the torque on b -k A dA/dphi_b. The pair of forces is equal and opposite
      // with a common line of action (V is invariant under rigid motions of the pair); `point`
      // is the point of that line nearest the overlap centroid, so torques follow from it as
      // for the paper's law.
      const double h = std::max(shared_side, kHexagonSide / inverse_length);
      const double k = Y * inverse_length / h;
      const Vec2 normal = -overlap.b_normal_sum / gradient_length;  // from a towards b
      const Vec2 tangent(normal.y(), -normal.x());                  // cross(tangent, normal) = 1
      // cross(point - centroid, normal) * |F| = torque on b about the centroid = -k A b_moment.
      out->kind = overlap.crossing_count == 2 ? ContactKind::kTwoCrossings : ContactKind::kManyCrossings;
      out->area = overlap.area;
      out->normal = normal;
      out->point = overlap.centroid - (overlap.b_moment / gradient_length) * tangent;
      out->force = k * overlap.area * gradient_length;
      out->energy = 0.5 * k * overlap.area * overlap.area;
      out->stiffness = k * gradient_length * gradient_length;
      return;
    }
  }
  Vec2 normal;
  Vec2 point;
  double chord_length;
  if (overlap.crossing_count == 2) {
    const Vec2 chord = overlap.second_crossing - overlap.first_crossing;
    normal = perp(chord);
    point = 0.5 * (overlap.first_crossing + overlap.second_crossing);
    chord_length = chord.norm();
    out->kind = ContactKind::kTwoCrossings;
  } else if (overlap.crossing_count > 2) {
    // With two crossings, the perpendicular to P1P2 through its midpoint is the line of action of
    // the area's gradient; with more, the force acts on that line too (the gradient is
    // perpendicular to the chord sum): at its point nearest the overlap centroid.
    normal = perp(overlap.chord_sum);
    point = overlap.centroid;
    const double gradient_length = overlap.b_normal_sum.norm();
    if (gradient_length > 1e-12 * (ra + rb)) {
      const Vec2 gradient_normal = -overlap.b_normal_sum / gradient_length;
      point -= (overlap.b_moment / gradient_length) * Vec2(gradient_normal.y(), -gradient_normal.x());
    }
    chord_length = overlap.chord_sum.norm();
    out->kind = ContactKind::kManyCrossings;
  } else {
    normal = centre_line;
    point = overlap.centroid;
    chord_length = 2.0 * std::sqrt(overlap.area);  // no contact line: a length of the overlap
    out->kind = ContactKind::kContained;
  }
  // With crossings the normal is perp of a chord (or chord sum) whose length is chord_length:
  // the same value (bit for bit without floating-point contraction: x^2 + y^2 = y^2 + x^2).
  double norm = out->kind == ContactKind::kContained ? normal.norm() : chord_length;
  if (!(norm > 1e-12 * (ra + rb))) {
    // Degenerate chord (or coincident centres): fall back to the centre line, then to x.
    normal = centre_line;
    norm = normal.norm();
    if (!(norm > 0)) {
      normal = Vec2(1, 0);
      norm = 1;
    }
  }
  normal /= norm;
  if (normal.dot(centre_line) < 0) normal = -normal;  // push j away from i
  out->area = overlap.area;
  out->normal = normal;
  out->point = point;
  out->force = Y * overlap.area * inverse_length;
  out->stiffness = Y * chord_length * inverse_length;
}

}  // namespace fragsim
