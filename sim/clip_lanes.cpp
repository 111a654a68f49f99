// SPDX-License-Identifier: GPL-3.0-or-later
// convex_overlap's thin-overlap path for eight pairs at once, one pair in each lane (clip_lanes.h).
//
// Compiled once for each target Highway supports (foreach_target.h) and chosen at run time; only
// the AVX-512 targets (8 doubles a vector) have a kernel, the others take no pair. Each lane runs
// the scalar clipper's steps (clip.cpp, clip_tagged and convex_overlap) with the same operations
// in the same order: A cut by B's first edge k0, then by k0 + 1 and k0 - 1 (the thin overlap), the
// zero-length segments dropped, the area, centroid and crossings. Where the scalar code branches
// on data the lanes compute both ways and keep one with a mask:
// - a cut that removes nothing gives its input back unchanged (every candidate is kept in
//   order), so the lanes always cut, where the scalar code skips such cuts;
// - the scalar cut writes each candidate at the output's end and advances the end when it is
//   kept; in the lanes the end is a vector (one per pair): every candidate is computed with the
//   row it takes in its lane (or none), then each output row is blended from the candidates
//   that took it;
// - a polygon's vertices are rows of vectors (row r: vertex r of every pair); a lane whose
//   polygon is shorter than the others ignores the rows past its count.
// Floating-point contraction is off for this file and for clip.cpp (CMakeLists.txt): an AVX-512
// target has fused multiply-add, and a build for another baseline could fuse the scalar code.
// NaN: Highway's Ne is an ordered compare (false for NaN, where C++'s != is true), so the tests
// that must treat NaN as C++ does use Eq and IsNaN.
// Test: ClipLanes.MatchesTheScalarClipperBitForBit (tests/test_clip_lanes.cpp).
#include "sim/clip_lanes.h"

#include <algorithm>
#include <atomic>
#include <cmath>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sim/clip_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace fragsim {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3

constexpr int kRows = 12;  // vertex rows of a lane polygon: more (never seen in a thin overlap) goes to scalar
using D = hn::FixedTag<double, kOverlapLanes>;
using DI = hn::RebindToSigned<D>;
using V = hn::Vec<D>;
using VI = hn::Vec<DI>;
using M = hn::Mask<D>;

struct LanePolygon {
  V x[kRows], y[kRows], tag[kRows];  // tag as in clip.cpp (>= 0: A's edge, < 0: ~B's edge), exact in a double
  V n;                               // vertex count of each lane
};

V row_index(int r) { return hn::Set(D(), static_cast<double>(r)); }

// Side values of p's first `rows` rows against the edge from e with direction d:
// cross(d, p - e), as clip.cpp computes them.
void side_values(const LanePolygon& p, int rows, V ex, V ey, V dx, V dy, V* s) {
  for (int r = 0; r < rows; ++r) s[r] = hn::Sub(hn::Mul(dx, hn::Sub(p.y[r], ey)), hn::Mul(dy, hn::Sub(p.x[r], ex)));
}

// Lanes where a side value of a vertex (row < n) is NaN.
M nan_sides(const LanePolygon& p, int rows, const V* s) {
  M nan = hn::Lt(p.n, hn::Zero(D()));  // none
  for (int r = 0; r < rows; ++r) nan = hn::Or(nan, hn::And(hn::Lt(row_index(r), p.n), hn::IsNaN(s[r])));
  return nan;
}

// clip.cpp's cut_into for every lane: cuts p (its first `rows` rows hold every lane's vertices)
// at an edge line, given the side values s and the edge's tag not_k (~k), into out. Lanes whose
// result would not fit in kRows rows are added to *overflow. Returns how many rows of out hold a
// vertex of some lane.
int cut(const LanePolygon& p, int rows, const V* s, V not_k, LanePolygon* out, M* overflow) {
  const D d;
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0);
  // The vertex before row 0 is each lane's last (row n - 1).
  V px = p.x[0], py = p.y[0], ptag = p.tag[0], ps = s[0];
  const V last = hn::Sub(p.n, one);
  for (int r = 1; r < rows; ++r) {
    const M is_last = hn::Eq(last, row_index(r));
    px = hn::IfThenElse(is_last, p.x[r], px);
    py = hn::IfThenElse(is_last, p.y[r], py);
    ptag = hn::IfThenElse(is_last, p.tag[r], ptag);
    ps = hn::IfThenElse(is_last, s[r], ps);
  }
  // Every candidate (a crossing and a vertex for each row) with the output row it takes in its
  // lane, -1 where it is not taken; taken candidates of a lane have distinct rows, 0, 1, 2, ...
  V cand_x[2 * kRows], cand_y[2 * kRows], cand_tag[2 * kRows], cand_row[2 * kRows];
  const V none = hn::Set(d, -1.0);
  V end = zero;  // each lane's output count so far
  for (int i = 0; i < rows; ++i) {
    const M active = hn::Lt(row_index(i), p.n);
    const V wx = p.x[i], wy = p.y[i], wtag = p.tag[i], ws = s[i];
    const M v_in = hn::Ge(ps, zero), w_in = hn::Ge(ws, zero);
    V denominator = hn::Sub(ps, ws);
    denominator = hn::IfThenElse(hn::Eq(denominator, zero), one, denominator);
    const V t = hn::Div(ps, denominator);
    const M crossing = hn::And(active, hn::Xor(v_in, w_in));
    const M keep = hn::And(active, w_in);
    // Leaving B's half-plane (v inside): the boundary continues along B's edge, tag ~k.
    cand_x[2 * i] = hn::Add(px, hn::Mul(t, hn::Sub(wx, px)));
    cand_y[2 * i] = hn::Add(py, hn::Mul(t, hn::Sub(wy, py)));
    cand_tag[2 * i] = hn::IfThenElse(v_in, not_k, ptag);
    cand_row[2 * i] = hn::IfThenElse(crossing, end, none);
    end = hn::Add(end, hn::IfThenElseZero(crossing, one));
    cand_x[2 * i + 1] = wx, cand_y[2 * i + 1] = wy, cand_tag[2 * i + 1] = wtag;
    cand_row[2 * i + 1] = hn::IfThenElse(keep, end, none);
    end = hn::Add(end, hn::IfThenElseZero(keep, one));
    px = wx, py = wy, ptag = wtag, ps = ws;
  }
  // Row r of the output: the candidate that took it (candidate c can take rows <= c only).
  const int out_rows = std::min(kRows, static_cast<int>(hn::GetLane(hn::MaxOfLanes(d, end))));
  out->x[0] = out->y[0] = out->tag[0] = zero;  // read as each lane's first vertex even when every lane is empty
  for (int r = 0; r < out_rows; ++r) {
    V x = zero, y = zero, tag = zero;
    const V row = row_index(r);
    for (int c = r; c < 2 * rows; ++c) {
      const M at = hn::Eq(cand_row[c], row);
      x = hn::IfThenElse(at, cand_x[c], x);
      y = hn::IfThenElse(at, cand_y[c], y);
      tag = hn::IfThenElse(at, cand_tag[c], tag);
    }
    out->x[r] = x, out->y[r] = y, out->tag[r] = tag;
  }
  *overflow = hn::Or(*overflow, hn::Gt(end, hn::Set(d, kRows)));
  out->n = end;
  return out_rows;
}

unsigned Kernel(const Vec2* base, const OverlapBatch& batch, ConvexOverlap* out, bool* overlaps) {
  const D d;
  const DI di;
  const double* xy = reinterpret_cast<const double*>(base);
  const auto used = hn::FirstN(di, static_cast<size_t>(std::clamp(batch.used, 0, kOverlapLanes)));
  const VI one_i = hn::Set(di, 1), zero_i = hn::Zero(di);
  const VI na = hn::LoadU(di, batch.na), nb = hn::LoadU(di, batch.nb);
  const V reach = hn::LoadU(d, batch.first_edge_reach);
  const auto sizes_fit = hn::And(hn::And(hn::Gt(na, hn::Set(di, 2)), hn::Lt(na, hn::Set(di, kOverlapLanes + 1))),
                                 hn::And(hn::Gt(nb, hn::Set(di, 3)), hn::Lt(nb, hn::Set(di, kMaxPolygonVertices + 1))));
  const auto k0_fits =
      hn::And(hn::Gt(hn::LoadU(di, batch.first_edge), hn::Set(di, -1)), hn::Lt(hn::LoadU(di, batch.first_edge), nb));
  const M usable = hn::And(hn::RebindMask(d, hn::And(used, hn::And(sizes_fit, k0_fits))), hn::Not(hn::IsNaN(reach)));
  uint8_t usable_bits[8] = {};
  hn::StoreMaskBits(d, usable, usable_bits);
  if (usable_bits[0] == 0) return 0;
  // Lanes not taken read no vertex of A (count 0) and B's first four vertices at base[0]
  // (results discarded; base holds at least four vertices, clip_lanes.h).
  const auto take = hn::RebindMask(di, usable);
  const VI n_a = hn::IfThenElseZero(take, na), n_b = hn::IfThenElse(take, nb, hn::Set(di, 4));
  const VI a_begin = hn::IfThenElseZero(take, hn::LoadU(di, batch.a_begin));
  const VI b_begin = hn::IfThenElseZero(take, hn::LoadU(di, batch.b_begin));
  const VI k0 = hn::IfThenElseZero(take, hn::LoadU(di, batch.first_edge));
  auto successor = [&](VI k) HWY_ATTR {
    const VI next = hn::Add(k, one_i);
    return hn::IfThenElseZero(hn::Lt(next, n_b), next);
  };
  const VI k1 = successor(k0), k2 = successor(k1);
  const VI k_last = hn::IfThenElse(hn::Eq(k0, zero_i), hn::Sub(n_b, one_i), hn::Sub(k0, one_i));
  // Each lane's vertex, x into *x and y into *y: per-element loads, not two gathers (a gather of
  // eight doubles costs more than eight loads on the machine measured, docs/performance.md#lanes).
  auto gather = [&](VI vertex, V* x, V* y) HWY_ATTR {
    alignas(64) int64_t index[kOverlapLanes];
    alignas(64) double tx[kOverlapLanes], ty[kOverlapLanes];
    hn::Store(vertex, di, index);
    for (int lane = 0; lane < kOverlapLanes; ++lane) tx[lane] = xy[2 * index[lane]], ty[lane] = xy[2 * index[lane] + 1];
    *x = hn::Load(d, tx);
    *y = hn::Load(d, ty);
  };
  V b0x, b0y, b1x, b1y, b2x, b2y, blx, bly;
  gather(hn::Add(b_begin, k0), &b0x, &b0y);
  gather(hn::Add(b_begin, k1), &b1x, &b1y);
  gather(hn::Add(b_begin, k2), &b2x, &b2y);
  gather(hn::Add(b_begin, k_last), &blx, &bly);
  auto edge_tag = [&](VI k) HWY_ATTR { return hn::ConvertTo(d, hn::Not(k)); };  // ~k

  // A's vertices into rows; rows past a lane's count repeat its last vertex (read, never kept).
  const int a_rows = std::max(3, static_cast<int>(hn::GetLane(hn::MaxOfLanes(di, n_a))));
  LanePolygon p, q;
  {
    const VI last = hn::Max(hn::Sub(n_a, one_i), zero_i);
    for (int r = 0; r < a_rows; ++r) {
      const VI vertex = hn::Add(a_begin, hn::Min(hn::Set(di, r), last));
      gather(vertex, &p.x[r], &p.y[r]);
      p.tag[r] = row_index(r);
    }
  }
  p.n = hn::ConvertTo(d, n_a);
  const V zero = hn::Zero(d), one = hn::Set(d, 1.0), three = hn::Set(d, 3.0);

  // The first edge k0, with the deepest vertex of A past it and A's extent (the duplicate test's
  // scale), as clip_tagged takes them on the way.
  V s[kRows];
  side_values(p, a_rows, b0x, b0y, hn::Sub(b1x, b0x), hn::Sub(b1y, b0y), s);
  V deepest = hn::Set(d, -INFINITY), scale = zero;
  M fallback = nan_sides(p, a_rows, s);
  for (int r = 0; r < a_rows; ++r) {
    // vmaxpd, not std::max: they differ for NaN (those lanes go to scalar) and for -0 against +0,
    // which only meets the comparison 2 deepest <= reach, where the two zeros are equal.
    deepest = hn::Max(deepest, s[r]);
    // Also vmaxpd: the values are >= +0, or NaN only where a coordinate is infinite, which makes
    // the lane not thin (deepest infinite) or a later side value NaN: scalar either way.
    scale = hn::Max(scale, hn::Max(hn::Abs(hn::Sub(p.x[r], p.x[0])), hn::Abs(hn::Sub(p.y[r], p.y[0]))));
  }
  int rows = cut(p, a_rows, s, edge_tag(k0), &q, &fallback);
  M empty = hn::Lt(q.n, three);  // no overlap: the scalar clipper stops here too
  // Thin (clip_tagged): only the edges next to k0 can cut; a lane that is not goes to scalar.
  const M thin = hn::And(hn::Gt(reach, zero), hn::Le(hn::Add(deepest, deepest), reach));
  fallback = hn::Or(fallback, hn::AndNot(empty, hn::Not(thin)));
  // Edge k0 + 1, then k0 - 1 (always cut: a cut that removes nothing changes nothing).
  side_values(q, rows, b1x, b1y, hn::Sub(b2x, b1x), hn::Sub(b2y, b1y), s);
  fallback = hn::Or(fallback, hn::AndNot(empty, nan_sides(q, rows, s)));
  rows = cut(q, rows, s, edge_tag(k1), &p, &fallback);
  empty = hn::Or(empty, hn::Lt(p.n, three));
  side_values(p, rows, blx, bly, hn::Sub(b0x, blx), hn::Sub(b0y, bly), s);
  fallback = hn::Or(fallback, hn::AndNot(empty, nan_sides(p, rows, s)));
  rows = cut(p, rows, s, edge_tag(k_last), &q, &fallback);
  empty = hn::Or(empty, hn::Lt(q.n, three));

  // Zero-length segments dropped: result[m] = v; m advances when |w - v| exceeds the tolerance,
  // w the next vertex (cyclically). Nearly always nothing is dropped and the polygon is q itself.
  const LanePolygon* overlap = &q;
  {
    const V tolerance = hn::Mul(hn::Set(d, 1e-13), scale);
    const V tolerance_sq = hn::Mul(tolerance, tolerance);
    const V last = hn::Sub(q.n, one);
    M keep[kRows];
    M dropped = hn::Lt(one, zero);  // none
    for (int i = 0; i < rows; ++i) {
      const M active = hn::Lt(row_index(i), q.n);
      const M wraps = hn::Eq(last, row_index(i));
      const V wx = i + 1 < rows ? hn::IfThenElse(wraps, q.x[0], q.x[i + 1]) : q.x[0];
      const V wy = i + 1 < rows ? hn::IfThenElse(wraps, q.y[0], q.y[i + 1]) : q.y[0];
      const V dx = hn::Sub(wx, q.x[i]), dy = hn::Sub(wy, q.y[i]);
      keep[i] = hn::And(active, hn::Gt(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)), tolerance_sq));
      dropped = hn::Or(dropped, hn::AndNot(keep[i], active));
    }
    if (!hn::AllFalse(d, hn::AndNot(empty, dropped))) {
      // Row r of the result: the last vertex written at r (vertex i is written at m, then kept
      // or overwritten by the next).
      V end = zero, row_of[kRows];
      for (int i = 0; i < rows; ++i) {
        row_of[i] = hn::IfThenElse(hn::Lt(row_index(i), q.n), end, hn::Set(d, -1.0));
        end = hn::Add(end, hn::IfThenElseZero(keep[i], one));
      }
      for (int r = 0; r < rows; ++r) {
        V x = zero, y = zero, tag = zero;
        for (int i = r; i < rows; ++i) {
          const M at = hn::Eq(row_of[i], row_index(r));
          x = hn::IfThenElse(at, q.x[i], x);
          y = hn::IfThenElse(at, q.y[i], y);
          tag = hn::IfThenElse(at, q.tag[i], tag);
        }
        p.x[r] = x, p.y[r] = y, p.tag[r] = tag;
      }
      p.n = end;
      overlap = &p;
    }
  }
  const LanePolygon& o_poly = *overlap;
  empty = hn::Or(empty, hn::Lt(o_poly.n, three));

  // convex_overlap: area and centroid moment about the first vertex o.
  const V ox = o_poly.x[0], oy = o_poly.y[0];
  const V last = hn::Sub(o_poly.n, one);
  V twice_area = zero, moment_x = zero, moment_y = zero;
  for (int i = 0; i < rows; ++i) {
    const M active = hn::Lt(row_index(i), o_poly.n);
    const M wraps = hn::Eq(last, row_index(i));
    const V next_x = i + 1 < rows ? hn::IfThenElse(wraps, o_poly.x[0], o_poly.x[i + 1]) : o_poly.x[0];
    const V next_y = i + 1 < rows ? hn::IfThenElse(wraps, o_poly.y[0], o_poly.y[i + 1]) : o_poly.y[0];
    const V px = hn::Sub(o_poly.x[i], ox), py = hn::Sub(o_poly.y[i], oy);
    const V qx = hn::Sub(next_x, ox), qy = hn::Sub(next_y, oy);
    const V w = hn::Sub(hn::Mul(px, qy), hn::Mul(py, qx));
    twice_area = hn::IfThenElse(active, hn::Add(twice_area, w), twice_area);
    moment_x = hn::IfThenElse(active, hn::Add(moment_x, hn::Mul(w, hn::Add(px, qx))), moment_x);
    moment_y = hn::IfThenElse(active, hn::Add(moment_y, hn::Mul(w, hn::Add(py, qy))), moment_y);
  }
  // Crossings: P1 the first start of an A-portion, P2 the first end after it (else the first end).
  V crossings = zero, chord_x = zero, chord_y = zero;
  V start_x = zero, start_y = zero, end_x = zero, end_y = zero, after_x = zero, after_y = zero;
  const M none = hn::Lt(one, zero);
  M have_start = none, have_end = none, have_after = none;
  {
    V previous_tag = o_poly.tag[0];
    for (int r = 1; r < rows; ++r)
      previous_tag = hn::IfThenElse(hn::Eq(last, row_index(r)), o_poly.tag[r], previous_tag);
    M previous_on_a = hn::Ge(previous_tag, zero);
    for (int i = 0; i < rows; ++i) {
      const M active = hn::Lt(row_index(i), o_poly.n);
      const M on_a = hn::Ge(o_poly.tag[i], zero);
      const M change = hn::And(active, hn::Xor(on_a, previous_on_a));
      const M starts = hn::And(change, on_a), ends = hn::AndNot(on_a, change);
      crossings = hn::Add(crossings, hn::IfThenElseZero(change, one));
      const V rx = hn::Sub(o_poly.x[i], ox), ry = hn::Sub(o_poly.y[i], oy);
      chord_x = hn::IfThenElse(starts, hn::Sub(chord_x, rx), hn::IfThenElse(ends, hn::Add(chord_x, rx), chord_x));
      chord_y = hn::IfThenElse(starts, hn::Sub(chord_y, ry), hn::IfThenElse(ends, hn::Add(chord_y, ry), chord_y));
      const M first_start = hn::AndNot(have_start, starts);
      start_x = hn::IfThenElse(first_start, o_poly.x[i], start_x);
      start_y = hn::IfThenElse(first_start, o_poly.y[i], start_y);
      const M first_end = hn::AndNot(have_end, ends);
      end_x = hn::IfThenElse(first_end, o_poly.x[i], end_x);
      end_y = hn::IfThenElse(first_end, o_poly.y[i], end_y);
      const M end_after_start = hn::And(hn::AndNot(have_after, ends), have_start);
      after_x = hn::IfThenElse(end_after_start, o_poly.x[i], after_x);
      after_y = hn::IfThenElse(end_after_start, o_poly.y[i], after_y);
      have_start = hn::Or(have_start, starts);
      have_end = hn::Or(have_end, ends);
      have_after = hn::Or(have_after, end_after_start);
      previous_on_a = hn::Or(hn::And(active, on_a), hn::AndNot(active, previous_on_a));
    }
  }
  // More than two crossings: the scalar code also takes the area's gradient; left to it.
  fallback = hn::Or(fallback, hn::AndNot(empty, hn::Gt(crossings, hn::Set(d, 2.0))));

  alignas(64) double area2[kOverlapLanes], mx[kOverlapLanes], my[kOverlapLanes], count[kOverlapLanes];
  alignas(64) double cx[kOverlapLanes], cy[kOverlapLanes], p1x[kOverlapLanes], p1y[kOverlapLanes];
  alignas(64) double p2x[kOverlapLanes], p2y[kOverlapLanes], o_x[kOverlapLanes], o_y[kOverlapLanes];
  hn::Store(twice_area, d, area2);
  hn::Store(moment_x, d, mx);
  hn::Store(moment_y, d, my);
  hn::Store(crossings, d, count);
  hn::Store(chord_x, d, cx);
  hn::Store(chord_y, d, cy);
  hn::Store(start_x, d, p1x);
  hn::Store(start_y, d, p1y);
  hn::Store(hn::IfThenElse(have_after, after_x, end_x), d, p2x);
  hn::Store(hn::IfThenElse(have_after, after_y, end_y), d, p2y);
  hn::Store(ox, d, o_x);
  hn::Store(oy, d, o_y);
  uint8_t empty_bits[8] = {}, fallback_bits[8] = {};
  hn::StoreMaskBits(d, empty, empty_bits);
  hn::StoreMaskBits(d, fallback, fallback_bits);
  const unsigned done = usable_bits[0] & ~static_cast<unsigned>(fallback_bits[0]);
  for (int lane = 0; lane < kOverlapLanes; ++lane) {
    if (!(done >> lane & 1)) continue;
    ConvexOverlap& o = out[lane];
    o = ConvexOverlap{};
    overlaps[lane] = false;
    if (empty_bits[0] >> lane & 1) continue;
    const double area = 0.5 * area2[lane];
    if (!(area > batch.area_tolerance[lane])) continue;
    o.area = area;
    o.centroid = Vec2(o_x[lane], o_y[lane]) + Vec2(mx[lane], my[lane]) / (3.0 * area2[lane]);
    o.crossing_count = static_cast<int>(count[lane]);
    overlaps[lane] = true;
    if (o.crossing_count == 0) continue;
    o.chord_sum = Vec2(cx[lane], cy[lane]);
    o.first_crossing = Vec2(p1x[lane], p1y[lane]);
    o.second_crossing = Vec2(p2x[lane], p2y[lane]);
  }
  return done;
}

int Width() { return kOverlapLanes; }

#else  // no kernel for this target

unsigned Kernel(const Vec2*, const OverlapBatch&, ConvexOverlap*, bool*) { return 0; }
int Width() { return 0; }

#endif

}  // namespace HWY_NAMESPACE
}  // namespace fragsim
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fragsim {
HWY_EXPORT(Kernel);
HWY_EXPORT(Width);

namespace {
std::atomic<bool> lanes_on{true};
}

bool lanes_available() {
  static const bool available = HWY_DYNAMIC_DISPATCH(Width)() == kOverlapLanes;
  return available;
}
bool lanes_enabled() { return lanes_on.load(std::memory_order_relaxed) && lanes_available(); }
void set_lanes_enabled(bool on) { lanes_on.store(on, std::memory_order_relaxed); }

unsigned convex_overlap_lanes(const Vec2* base, const OverlapBatch& batch, ConvexOverlap* out, bool* overlaps) {
  if (!lanes_enabled()) return 0;
  return HWY_DYNAMIC_DISPATCH(Kernel)(base, batch, out, overlaps);
}
}  // namespace fragsim
#endif
