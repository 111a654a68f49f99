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
int clip_tagged(const Vec2* a, int na, const Vec2* b, int nb, TaggedVertex* result, int first_edge = 0) {
  if (na < 3 || nb < 3 || na > kMaxPolygonVertices || nb > kMaxPolygonVertices) return 0;
  TaggedVertex buffer[2][kBufferSize];
  TaggedVertex* current = buffer[0];
  TaggedVertex* next = buffer[1];
  int n = na;
  // Scale for the duplicate test: the extent of A around its first vertex.
  double scale = 0;
  for (int k = 0; k < na; ++k) {
    current[k] = {a[k], k};
    scale = std::max(scale, std::max(std::abs(a[k].x() - a[0].x()), std::abs(a[k].y() - a[0].y())));
  }
  const double duplicate_tolerance_sq = (1e-13 * scale) * (1e-13 * scale);

  double side[kBufferSize];
  int k = first_edge;
  for (int step = 0; step < nb && n >= 3; ++step, k = k + 1 == nb ? 0 : k + 1) {
    const Vec2 e0 = b[k];
    const Vec2 d = b[k + 1 == nb ? 0 : k + 1] - e0;
    double min_side = INFINITY;
    for (int i = 0; i < n; ++i) {
      side[i] = cross(d, current[i].p - e0);
      min_side = std::min(min_side, side[i]);
    }
    if (min_side >= 0) continue;  // this edge cuts nothing off
    int m = 0;
    int previous = n - 1;
    for (int i = 0; i < n; previous = i++) {
      const TaggedVertex& v = current[previous];
      const TaggedVertex& w = current[i];
      const double s_v = side[previous], s_w = side[i];
      const bool v_in = s_v >= 0, w_in = s_w >= 0;
      if (v_in != w_in) {
        const double t = s_v / (s_v - s_w);
        const Vec2 crossing = v.p + t * (w.p - v.p);
        // Leaving B's half-plane: the boundary continues along B's edge k.
        next[m++] = {crossing, v_in ? ~k : v.tag};
      }
      if (w_in) next[m++] = w;
    }
    std::swap(current, next);
    n = m;
  }
  if (n < 3) return 0;

  // Drop zero-length segments; the vertex that survives keeps the tag of the outgoing segment.
  int m = 0;
  for (int i = 0; i < n; ++i) {
    const TaggedVertex& v = current[i];
    const TaggedVertex& w = current[i + 1 == n ? 0 : i + 1];
    if ((w.p - v.p).squaredNorm() <= duplicate_tolerance_sq) continue;
    result[m++] = v;
  }
  return m >= 3 ? m : 0;
}

}  // namespace

bool convex_overlap(const Vec2* a, int na, const Vec2* b, int nb, ConvexOverlap* out,
                    double area_tolerance, int first_edge, bool area_gradient) {
  *out = ConvexOverlap{};
  TaggedVertex v[kBufferSize];
  const int n = clip_tagged(a, na, b, nb, v, first_edge);
  if (n == 0) return false;

  const Vec2 o = v[0].p;
  double twice_area = 0;
  Vec2 moment = Vec2::Zero();
  for (int i = 0; i < n; ++i) {
    const Vec2 p = v[i].p - o, q = v[(i + 1) % n].p - o;
    const double w = cross(p, q);
    twice_area += w;
    moment += w * (p + q);
  }
  const double area = 0.5 * twice_area;
  if (!(area > area_tolerance)) return false;
  out->area = area;
  out->centroid = o + moment / (3.0 * twice_area);
  for (int i = 0; area_gradient && i < n; ++i) {
    if (v[i].tag >= 0) continue;  // on A's boundary
    const Vec2 p = v[i].p, q = v[(i + 1) % n].p;
    const Vec2 normal_ds(q.y() - p.y(), p.x() - q.x());  // outward (the overlap is CCW)
    out->b_normal_sum += normal_ds;
    out->b_moment += cross(0.5 * (p + q) - out->centroid, normal_ds);
  }

  // Crossings: where the boundary switches between A and B.
  int start_of_first_portion = -1;
  for (int i = 0; i < n; ++i) {
    const bool previous_on_a = v[(i + n - 1) % n].tag >= 0;
    const bool on_a = v[i].tag >= 0;
    if (previous_on_a == on_a) continue;
    ++out->crossing_count;
    if (on_a && start_of_first_portion < 0) start_of_first_portion = i;
  }
  if (out->crossing_count == 0) return true;

  // Walk each A-portion from its start crossing to its end crossing, summing the chords.
  bool first_portion = true;
  for (int step = 0; step < n; ++step) {
    const int i = (start_of_first_portion + step) % n;
    const bool starts_a = v[i].tag >= 0 && v[(i + n - 1) % n].tag < 0;
    if (!starts_a) continue;
    int j = i;
    while (v[j].tag >= 0) j = (j + 1) % n;  // first vertex whose outgoing segment is on B
    out->chord_sum += v[j].p - v[i].p;
    if (first_portion) {
      out->first_crossing = v[i].p;
      out->second_crossing = v[j].p;
      first_portion = false;
    }
  }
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
