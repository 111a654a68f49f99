// SPDX-License-Identifier: GPL-3.0-or-later
// compute_contact's early out with a polygon's vertices in the lanes (separation_lanes.h).
//
// Compiled once for each target Highway supports (foreach_target.h) and chosen at run time; only
// the AVX-512 targets have a kernel. The edge vectors, dot products and side values are
// contact.cpp's (facing, outside_edge) with contraction off for this file (CMakeLists.txt):
// - facing keeps the first edge whose dot product exceeds every earlier one, NaN never: the
//   first lane holding the largest number, edge 0 when there is none;
// - outside_edge fails at a side value above the limit (NaN is not above it): any lane above.
// The polygons are read with masked loads: nothing past a polygon's vertices.
#include "sim/separation_lanes.h"

#include <algorithm>
#include <cmath>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sim/separation_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace fragsim {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3

using D = hn::FixedTag<double, kLanes>;
using V = hn::Vec<D>;
using M = hn::Mask<D>;

static_assert(sizeof(Vec2) == 2 * sizeof(double), "Vec2: x, y");

// A polygon of n <= kLanes vertices in lanes: vertex k and its successor (k + 1, or 0 for the
// last) in lane k; lanes past n hold zeros.
struct LanePolygon {
  V x, y, next_x, next_y;
  M used;
};

HWY_INLINE LanePolygon Load(const Vec2* v, int n) {
  const D d;
  const double* xy = v[0].data();
  const auto m_lo = hn::FirstN(d, static_cast<size_t>(std::min(2 * n, kLanes)));
  const auto m_hi = hn::FirstN(d, static_cast<size_t>(std::max(0, 2 * n - kLanes)));
  const V lo = hn::MaskedLoad(m_lo, d, xy), hi = hn::MaskedLoad(m_hi, d, xy + kLanes);
  LanePolygon p;
  p.x = hn::ConcatEven(d, hi, lo);
  p.y = hn::ConcatOdd(d, hi, lo);
  p.used = hn::FirstN(d, static_cast<size_t>(n));
  // The successor: vertex k + 1 in lane k (masked loads from v + 1), vertex 0 in lane n - 1.
  const auto s_lo = hn::FirstN(d, static_cast<size_t>(std::min(2 * (n - 1), kLanes)));
  const auto s_hi = hn::FirstN(d, static_cast<size_t>(std::max(0, 2 * (n - 1) - kLanes)));
  const V slo = hn::MaskedLoad(s_lo, d, xy + 2), shi = hn::MaskedLoad(s_hi, d, xy + 2 + kLanes);
  const auto last = hn::Eq(hn::Iota(d, 0.0), hn::Set(d, static_cast<double>(n - 1)));
  p.next_x = hn::IfThenElse(last, hn::Set(d, v[0].x()), hn::ConcatEven(d, shi, slo));
  p.next_y = hn::IfThenElse(last, hn::Set(d, v[0].y()), hn::ConcatOdd(d, shi, slo));
  return p;
}

// contact.cpp's facing(edges, n, towards).
HWY_INLINE int Facing(const LanePolygon& p, const Vec2& towards) {
  const D d;
  const V dx = hn::Sub(p.next_x, p.x), dy = hn::Sub(p.next_y, p.y);
  const V dot = hn::Sub(hn::Mul(dy, hn::Set(d, towards.x())), hn::Mul(dx, hn::Set(d, towards.y())));
  const V none = hn::Set(d, -INFINITY);
  const V counted = hn::IfThenElse(hn::AndNot(hn::IsNaN(dot), p.used), dot, none);
  const V best = hn::MaxOfLanes(d, counted);
  if (!(hn::GetLane(best) > -INFINITY)) return 0;  // no dot product above -inf: the scalar loop keeps edge 0
  return static_cast<int>(hn::FindFirstTrue(d, hn::And(hn::Eq(counted, best), p.used)));
}

// contact.cpp's outside_edge(edges, ne, k, points, np, depth): edge k of `edges` (vertices v),
// against the points in lanes.
HWY_INLINE bool Outside(const Vec2* v, int n, int k, const LanePolygon& points, double depth) {
  const D d;
  const Vec2 e0 = v[k];
  const Vec2 e = v[k + 1 == n ? 0 : k + 1] - e0;
  const double limit = depth * e.norm();
  const V side = hn::Sub(hn::Mul(hn::Set(d, e.x()), hn::Sub(points.y, hn::Set(d, e0.y()))),
                         hn::Mul(hn::Set(d, e.y()), hn::Sub(points.x, hn::Set(d, e0.x()))));
  return hn::AllFalse(d, hn::And(hn::Gt(side, hn::Set(d, limit)), points.used));
}

int Separated(const Vec2* a, int na, const Vec2& ca, const Vec2* b, int nb, const Vec2& cb, double depth,
              int* b_facing) {
  if (na > kLanes || nb > kLanes || na < 1 || nb < 1) return -1;
  const LanePolygon pa = Load(a, na), pb = Load(b, nb);
  *b_facing = Facing(pb, ca - cb);
  if (Outside(b, nb, *b_facing, pa, depth)) return 1;
  return Outside(a, na, Facing(pa, cb - ca), pb, depth) ? 1 : 0;
}

#else  // no kernel for this target

int Separated(const Vec2*, int, const Vec2&, const Vec2*, int, const Vec2&, double, int*) { return -1; }

#endif

}  // namespace HWY_NAMESPACE
}  // namespace fragsim
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fragsim {
HWY_EXPORT(Separated);

int separated_lanes(const Vec2* a, int na, const Vec2& ca, const Vec2* b, int nb, const Vec2& cb, double depth,
                    int* b_facing) {
  if (!lanes_enabled()) return -1;
  return HWY_DYNAMIC_DISPATCH(Separated)(a, na, ca, b, nb, cb, depth, b_facing);
}
}  // namespace fragsim
#endif
