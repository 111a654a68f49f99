// SPDX-License-Identifier: GPL-3.0-or-later
// World::geometry_range with a polygon's vertices in the lanes (geometry_lanes.h).
//
// Compiled once for each target Highway supports (foreach_target.h) and chosen at run time; only
// the AVX-512 targets have a kernel. Each vertex is centre + rotate(local, c, s) as in the scalar
// code, with contraction off for this file (CMakeLists.txt). The polygon's vertices are read and
// written with masked loads and stores: nothing past the polygon is touched (the next polygons
// may be another thread's).
#include "sim/geometry_lanes.h"

#include <algorithm>
#include <cmath>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sim/geometry_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace fragsim {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3

using D = hn::FixedTag<double, kLanes>;
using V = hn::Vec<D>;

static_assert(sizeof(Vec2) == 2 * sizeof(double), "Vec2: x, y");

bool Geometry(const GeometryArrays& g, int64_t begin, int64_t end) {
  const D d;
  const V inf = hn::Set(d, INFINITY), minus_inf = hn::Set(d, -INFINITY);
  for (int64_t k = begin; k < end; ++k) {
    const double c = std::cos(g.phi[k]), s = std::sin(g.phi[k]);
    g.cos_phi[k] = c;
    g.sin_phi[k] = s;
    const V vc = hn::Set(d, c), vs = hn::Set(d, s), cx = hn::Set(d, g.x[k]), cy = hn::Set(d, g.y[k]);
    V x0 = inf, x1 = minus_inf, y0 = inf, y1 = minus_inf;
    const int first = g.vertex_begin[k], n = g.vertex_begin[k + 1] - first;
    for (int done = 0; done < n; done += kLanes) {
      const int left = n - done;
      const auto m_lo = hn::FirstN(d, static_cast<size_t>(std::min(2 * left, kLanes)));
      const auto m_hi = hn::FirstN(d, static_cast<size_t>(std::max(0, std::min(2 * left - kLanes, kLanes))));
      // The second vector's address only where it holds a vertex (past the array's end a pointer
      // may not even be formed); with an empty mask either address loads nothing.
      const bool two = 2 * left > kLanes;
      const double* in = g.local[first + done].data();
      const V lo = hn::MaskedLoad(m_lo, d, in), hi = hn::MaskedLoad(m_hi, d, two ? in + kLanes : in);
      const V lx = hn::ConcatEven(d, hi, lo), ly = hn::ConcatOdd(d, hi, lo);
      // centre + rotate(local, c, s) = (cx + (c lx - s ly), cy + (s lx + c ly))
      const V wx = hn::Add(cx, hn::Sub(hn::Mul(vc, lx), hn::Mul(vs, ly)));
      const V wy = hn::Add(cy, hn::Add(hn::Mul(vs, lx), hn::Mul(vc, ly)));
      alignas(64) double out[2 * kLanes];
      hn::StoreInterleaved2(wx, wy, d, out);
      double* w = g.world[first + done].data();
      hn::BlendedStore(hn::Load(d, out), m_lo, d, w);
      hn::BlendedStore(hn::Load(d, out + kLanes), m_hi, d, two ? w + kLanes : w);
      const auto used = hn::FirstN(d, static_cast<size_t>(std::min(left, kLanes)));
      const auto ux = hn::AndNot(hn::IsNaN(wx), used), uy = hn::AndNot(hn::IsNaN(wy), used);
      x0 = hn::Min(x0, hn::IfThenElse(ux, wx, inf));
      x1 = hn::Max(x1, hn::IfThenElse(ux, wx, minus_inf));
      y0 = hn::Min(y0, hn::IfThenElse(uy, wy, inf));
      y1 = hn::Max(y1, hn::IfThenElse(uy, wy, minus_inf));
    }
    g.box_min_x[k] = hn::GetLane(hn::MinOfLanes(d, x0));
    g.box_max_x[k] = hn::GetLane(hn::MaxOfLanes(d, x1));
    g.box_min_y[k] = hn::GetLane(hn::MinOfLanes(d, y0));
    g.box_max_y[k] = hn::GetLane(hn::MaxOfLanes(d, y1));
  }
  return true;
}

#else  // no kernel for this target

bool Geometry(const GeometryArrays&, int64_t, int64_t) { return false; }

#endif

}  // namespace HWY_NAMESPACE
}  // namespace fragsim
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fragsim {
HWY_EXPORT(Geometry);

void geometry_scalar(const GeometryArrays& g, int64_t begin, int64_t end) {
  for (int64_t k = begin; k < end; ++k) {
    const double c = std::cos(g.phi[k]), s = std::sin(g.phi[k]);
    g.cos_phi[k] = c;
    g.sin_phi[k] = s;
    const Vec2 centre(g.x[k], g.y[k]);
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int v = g.vertex_begin[k]; v < g.vertex_begin[k + 1]; ++v) {
      const Vec2 p = centre + rotate(g.local[v], c, s);
      g.world[v] = p;
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x());
      y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    }
    g.box_min_x[k] = x0, g.box_max_x[k] = x1, g.box_min_y[k] = y0, g.box_max_y[k] = y1;
  }
}

bool geometry_lanes(const GeometryArrays& g, int64_t begin, int64_t end) {
  return lanes_enabled() && HWY_DYNAMIC_DISPATCH(Geometry)(g, begin, end);
}
}  // namespace fragsim
#endif
