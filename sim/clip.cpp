// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/clip.h"

#include <algorithm>
#include <cmath>

namespace fragsim {
namespace {

constexpr int kBufferSize = 2 * kMaxPolygonVertices + 2;

// An overlap vertex; tag says on whose boundary the segment starting here lies:
// tag >= 0 is edge `tag` of A, tag < 0 is edge `~tag` of B.
struct TaggedVertex {
  Vec2 p;
  int tag;
};

// Clips A by every edge line of B (inside = left of the directed edge, points on the line count
// as inside). Returns the vertex count of the tagged overlap polygon (0 if empty), deduplicated.
//
// Thin overlaps (the touching case: neighbours pressed together across a side) skip most edges.
// Once A is clipped by B's first edge k, let delta be the deepest that any of A's vertices
// reaches past that edge's line into B, and reach the shallowest that any other vertex of B lies
// past it. When 2 delta <= reach and reach > 0, B's part of the band of depth <= delta is
// bounded by edges k-1, k and k+1 alone (B is convex and its other vertices, hence its other
// edges, lie deeper than the band), so no other edge can cut anything and those are skipped.
// The overlap is the same; its vertices may differ by round-off from clipping by every edge in
// turn. reach > 0 is needed: a zero-length edge k (repeated vertices) gives delta = reach = 0 and says nothing; the
// first version lacked it, and the clip fuzzer found such a B with three repeated vertices
// (tests/fuzz/corpus_clip/regression_thin_skip_repeated_vertex). For a convex B the minimum over
// every other vertex is that of the two next to edge k (depth rises, then falls, around B); it
// is taken over all of them anyway (edge_reach), so that a B made slightly non-convex by
// round-off is judged by its real vertices. A caller that keeps reach (the simulator, from each
// bonded neighbour's body frame: it does not change as B moves rigidly) passes it instead; then
// B is judged by its body-frame vertices. The factor 2 covers the round-off between the two
// frames unless reach itself is of that order (a nearly collinear vertex next to edge k), and
// then anything the shortcut misses is thinner than delta, itself round-off there. Where the
// decision flips, the two ways agree up to round-off, not bit for bit. Tests: test_clip_cgal.cpp
// (pressed neighbours) and test_clip.cpp (a press into a thin rectangle, deeper than the skip
// allows; repeated vertices; a reach from the body frame).

int clip_tagged(const Vec2* a, int na, const Vec2* b, int nb, TaggedVertex* result, int first_edge = 0,
                double first_edge_reach = NAN) {
  if (na < 3 || nb < 3 || na > kMaxPolygonVertices || nb > kMaxPolygonVertices) return 0;
  TaggedVertex buffer[2][kBufferSize];
  TaggedVertex* current = buffer[0];
  TaggedVertex* next = buffer[1];
  int n = 0;

  auto successor = [nb](int k) { return (k + 1) & -static_cast<int>(k + 1 < nb); };  // (k + 1) mod nb, branch-free
  double side[kBufferSize], side_last[kBufferSize];
  // Cuts a polygon of `count` vertices, vertex(i) each, at edge k's line into `out`, given each
  // vertex's side value there (cross(edge, p - start): |edge| times the depth past the line into
  // B; >= 0 is kept); returns the vertex count. When nothing is cut, out is a copy.
  // Branch-free: each candidate is written and kept by advancing m (whether an edge is crossed
  // is data-dependent and mispredicts often; a rejected candidate is overwritten).
  auto cut_into = [](int count, auto vertex, int k, const double* s, TaggedVertex* out) {
    int m = 0;
    int previous = count - 1;
    for (int i = 0; i < count; previous = i++) {
      const auto& v = vertex(previous);  // a reference into a buffer, or a vertex of A made here
      const auto& w = vertex(i);
      const double s_v = s[previous], s_w = s[i];
      const bool v_in = s_v >= 0, w_in = s_w >= 0;
      const double denominator = s_v - s_w;
      const double t = s_v / (denominator != 0 ? denominator : 1.0);
      // Leaving B's half-plane: the boundary continues along B's edge k.
      const int keep_mask = -static_cast<int>(v_in);  // all ones when v is inside: the tag becomes ~k
      out[m] = {v.p + t * (w.p - v.p), v.tag ^ ((v.tag ^ ~k) & keep_mask)};
      m += v_in != w_in;
      out[m] = w;
      m += w_in;
    }
    return m;
  };
  auto cut = [&](int k, const double* s) {
    n = cut_into(
        n, [&](int i) -> const TaggedVertex& { return current[i]; }, k, s, next);
    std::swap(current, next);
  };
  // Clips the current polygon by edge k's line (nothing to do when every vertex is inside).
  auto clip_by_edge = [&](int k) {
    const Vec2 e0 = b[k];
    const Vec2 d = b[successor(k)] - e0;
    double min_side = INFINITY;
    for (int i = 0; i < n; ++i) {
      side[i] = cross(d, current[i].p - e0);
      min_side = std::min(min_side, side[i]);
    }
    if (min_side < 0) cut(k, side);
  };

  const int k0 = first_edge, k1 = successor(k0), k_last = k0 == 0 ? nb - 1 : k0 - 1;
  // The first edge clips A itself, read in place (vertex k of A starts A's edge k: tag k), into
  // the current polygon; the side loop also takes the scale of the duplicate test on the way
  // (A's extent around its first vertex).
  double deepest = -INFINITY, scale = 0;
  {
    const Vec2 e0 = b[k0];
    const Vec2 d = b[k1] - e0;
    double min_side = INFINITY;
    for (int i = 0; i < na; ++i) {
      side[i] = cross(d, a[i] - e0);
      min_side = std::min(min_side, side[i]);
      deepest = std::max(deepest, side[i]);
      scale = std::max(scale, std::max(std::abs(a[i].x() - a[0].x()), std::abs(a[i].y() - a[0].y())));
    }
    auto vertex_of_a = [a](int i) { return TaggedVertex{a[i], i}; };
    if (min_side >= 0) {  // nothing cut (a NaN side counts as inside here, as in clip_by_edge)
      for (int i = 0; i < na; ++i) current[i] = vertex_of_a(i);
      n = na;
    } else {
      n = cut_into(na, vertex_of_a, k0, side, current);
    }
  }
  const double duplicate_tolerance_sq = (1e-13 * scale) * (1e-13 * scale);
  bool thin = false;
  if (nb > 3 && n >= 3) {
    const double reach = std::isnan(first_edge_reach) ? edge_reach(b, nb, k0) : first_edge_reach;
    thin = reach > 0 && 2 * deepest <= reach;
  }
  if (thin) {
    // Edges k1 and k_last in one loop over the polygon; when k1 cuts nothing, k_last's side values
    // are those of the same polygon (after a cut by k1 they are taken again).
    if (n >= 3) {
      const Vec2 e1 = b[k1], d1 = b[successor(k1)] - e1;
      const Vec2 e_last = b[k_last], d_last = b[k0] - e_last;  // k_last's successor is k0
      double min_1 = INFINITY, min_last = INFINITY;
      for (int i = 0; i < n; ++i) {
        side[i] = cross(d1, current[i].p - e1);
        side_last[i] = cross(d_last, current[i].p - e_last);
        min_1 = std::min(min_1, side[i]);
        min_last = std::min(min_last, side_last[i]);
      }
      if (min_1 < 0) {
        cut(k1, side);
        if (n >= 3) clip_by_edge(k_last);
      } else if (min_last < 0) {
        cut(k_last, side_last);
      }
    }
  } else {
    for (int step = 1, k = k1; step < nb && n >= 3; ++step, k = successor(k)) clip_by_edge(k);
  }
  if (n < 3) return 0;

  // Drop zero-length segments; the vertex that survives keeps the tag of the outgoing segment.
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const TaggedVertex& v = current[i];
    const TaggedVertex& w = current[i + 1 == n ? 0 : i + 1];
    result[m] = v;
    m += (w.p - v.p).squaredNorm() > duplicate_tolerance_sq;
  }
  return m >= 3 ? m : 0;
}

}  // namespace

double edge_reach(const Vec2* b, int nb, int k) {
  const int k1 = k + 1 == nb ? 0 : k + 1;
  const Vec2 d = b[k1] - b[k];
  double reach = INFINITY;
  for (int j = 0; j < nb; ++j) reach = std::min(reach, j == k || j == k1 ? INFINITY : cross(d, b[j] - b[k]));
  return reach;
}

bool convex_overlap(const Vec2* a, int na, const Vec2* b, int nb, ConvexOverlap* out, double area_tolerance,
                    int first_edge, bool area_gradient, double first_edge_reach) {
  *out = ConvexOverlap{};
  TaggedVertex v[kBufferSize];
  const int n = clip_tagged(a, na, b, nb, v, first_edge, first_edge_reach);
  if (n == 0) return false;

  const Vec2 o = v[0].p;
  double twice_area = 0;
  Vec2 moment = Vec2::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec2 p = v[i].p - o, q = v[i + 1 == n ? 0 : i + 1].p - o;
    const double w = cross(p, q);
    twice_area += w;
    moment += w * (p + q);
  }
  const double area = 0.5 * twice_area;
  if (!(area > area_tolerance)) return false;
  out->area = area;
  out->centroid = o + moment / (3.0 * twice_area);

  // Crossings: where the boundary switches between A and B. Vertex i starts an A-portion when
  // its outgoing segment is on A and the one before it on B; it ends one in the opposite case.
  // The chords sum to (sum of ends) - (sum of starts). P1 is the first start in vertex order,
  // P2 the first end after it (cyclically).
  int first_start = -1, first_end = -1, end_after_start = -1;
  Vec2 chord_sum = Vec2::Zero();
  bool previous_on_a = v[n - 1].tag >= 0;
  for (int i = 0; i < n; ++i) {
    const bool on_a = v[i].tag >= 0;
    if (on_a != previous_on_a) {
      ++out->crossing_count;
      if (on_a) {
        chord_sum -= v[i].p - o;  // relative to o: the chords are short, the positions not
        if (first_start < 0) first_start = i;
      } else {
        chord_sum += v[i].p - o;
        if (first_end < 0) first_end = i;
        if (first_start >= 0 && end_after_start < 0) end_after_start = i;
      }
    }
    previous_on_a = on_a;
  }
  // The area's gradient: asked for, or with more than two crossings, where both contact laws
  // put the force on its line (the rare case; two crossings under the paper's law do without).
  for (int i = 0; (area_gradient || out->crossing_count > 2) && i < n; ++i) {
    if (v[i].tag >= 0) continue;  // on A's boundary
    const Vec2 p = v[i].p, q = v[i + 1 == n ? 0 : i + 1].p;
    const Vec2 normal_ds(q.y() - p.y(), p.x() - q.x());  // outward (the overlap is CCW)
    out->b_normal_sum += normal_ds;
    out->b_moment += cross(0.5 * (p + q) - out->centroid, normal_ds);
  }
  if (out->crossing_count == 0) return true;
  out->chord_sum = chord_sum;
  out->first_crossing = v[first_start].p;
  out->second_crossing = v[end_after_start >= 0 ? end_after_start : first_end].p;
  return true;
}

double convex_overlap_area(const Vec2* a, int na, const Vec2* b, int nb) {
  ConvexOverlap overlap;
  convex_overlap(a, na, b, nb, &overlap);
  return overlap.area;
}

int convex_intersection(const Vec2* a, int na, const Vec2* b, int nb, Vec2* out) {
  TaggedVertex v[kBufferSize];
  const int n = clip_tagged(a, na, b, nb, v);
  for (int i = 0; i < n; ++i) out[i] = v[i].p;
  return n;
}

}  // namespace fragsim
