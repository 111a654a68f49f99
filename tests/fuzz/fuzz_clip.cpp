// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the convex clipper and the contact built on it. Two convex polygons are
// made from the input (points on ellipses at sorted angles, so convex by construction, from
// tiny to huge, with repeated and nearly repeated vertices). Invariants checked: the overlap
// area lies in [0, min(A_i, A_j)], it is symmetric, and nothing is NaN. Where the CPU has
// AVX-512, the vector lanes must also give the scalar code's results bit for bit: the early out
// of separation_lanes.h (answer and facing edge) and convex_overlap_lanes (clip_lanes.h, the
// pair in lane 0 from B's facing edge, with its reach), whenever they take the pair.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "sim/clip.h"
#include "sim/clip_lanes.h"
#include "sim/contact.h"
#include "sim/polygon.h"
#include "sim/separation_lanes.h"

namespace {

struct Bytes {
  const uint8_t* data;
  size_t size, at = 0;
  uint32_t next() {
    uint32_t v = 0;
    for (int k = 0; k < 4; ++k) v = (v << 8) | (at < size ? data[at++] : 0);
    return v;
  }
  double unit() { return next() / 4294967296.0; }  // [0, 1)
};

std::vector<fragsim::Vec2> polygon(Bytes& b) {
  const int n = 3 + static_cast<int>(b.next() % 10);
  const double cx = (b.unit() - 0.5) * 4, cy = (b.unit() - 0.5) * 4;
  const double scale = std::pow(10.0, (b.unit() - 0.5) * 6);  // 1e-3 .. 1e3
  const double rx = scale * (0.1 + b.unit()), ry = scale * (0.1 + b.unit());
  std::vector<double> angle(n);
  for (double& a : angle) a = 2 * M_PI * b.unit();
  std::sort(angle.begin(), angle.end());
  std::vector<fragsim::Vec2> p;
  for (double a : angle) p.emplace_back(cx * scale + rx * std::cos(a), cy * scale + ry * std::sin(a));
  return p;
}

void check(bool ok, const char* what) {
  if (!ok) {
    std::fprintf(stderr, "clipper invariant broken: %s\n", what);
    std::abort();
  }
}

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }
bool same_bits(const fragsim::Vec2& x, const fragsim::Vec2& y) {
  return same_bits(x.x(), y.x()) && same_bits(x.y(), y.y());
}

// The lanes against the scalar code for the pair (a, c), wherever the lanes take it.
void check_lanes(const std::vector<fragsim::Vec2>& a, const std::vector<fragsim::Vec2>& c, const fragsim::Vec2& ca,
                 const fragsim::Vec2& cc, double depth, double area_tolerance) {
  if (!fragsim::lanes_available()) return;
  const int na = static_cast<int>(a.size()), nc = static_cast<int>(c.size());
  int facing_lanes = -1, facing_scalar = -2;
  const int lanes = fragsim::separated_lanes(a.data(), na, ca, c.data(), nc, cc, depth, &facing_lanes);
  const int scalar = fragsim::separated_scalar(a.data(), na, ca, c.data(), nc, cc, depth, &facing_scalar);
  if (lanes >= 0)
    check(lanes == scalar && facing_lanes == facing_scalar, "separation lanes differ from the scalar code");
  // The clip lanes, from c's facing edge with its reach (a number: the lanes need one).
  const double reach = fragsim::edge_reach(c.data(), nc, facing_scalar);
  if (std::isnan(reach)) return;
  std::vector<fragsim::Vec2> base(a);
  base.insert(base.end(), c.begin(), c.end());
  while (base.size() < 4) base.push_back(base.back());  // the lanes not taken read base[0..3]
  fragsim::OverlapBatch batch;
  batch.used = 1;
  batch.a_begin[0] = 0, batch.na[0] = na, batch.b_begin[0] = na, batch.nb[0] = nc;
  batch.first_edge[0] = facing_scalar, batch.first_edge_reach[0] = reach, batch.area_tolerance[0] = area_tolerance;
  fragsim::ConvexOverlap out[fragsim::kOverlapLanes], expected;
  bool overlaps[fragsim::kOverlapLanes];
  if (!(fragsim::convex_overlap_lanes(base.data(), batch, out, overlaps) & 1)) return;
  const bool scalar_overlaps =
      fragsim::convex_overlap(a.data(), na, c.data(), nc, &expected, area_tolerance, facing_scalar, false, reach);
  check(overlaps[0] == scalar_overlaps, "clip lanes: overlap differs from the scalar code");
  if (!scalar_overlaps) return;
  const fragsim::ConvexOverlap& o = out[0];
  check(same_bits(o.area, expected.area) && same_bits(o.centroid, expected.centroid) &&
            o.crossing_count == expected.crossing_count && same_bits(o.first_crossing, expected.first_crossing) &&
            same_bits(o.second_crossing, expected.second_crossing) && same_bits(o.chord_sum, expected.chord_sum) &&
            same_bits(o.b_normal_sum, expected.b_normal_sum) && same_bits(o.b_moment, expected.b_moment),
        "clip lanes differ from the scalar code");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes b{data, size};
  const auto a = polygon(b);
  auto c = (b.next() & 3) == 0 ? a : polygon(b);  // sometimes identical
  const double area_a = fragsim::polygon_signed_area(a.data(), static_cast<int>(a.size()));
  const double area_c = fragsim::polygon_signed_area(c.data(), static_cast<int>(c.size()));
  if (!(area_a > 0) || !(area_c > 0)) return 0;  // degenerate input (collinear angles)
  const double ac =
      fragsim::convex_overlap_area(a.data(), static_cast<int>(a.size()), c.data(), static_cast<int>(c.size()));
  const double ca =
      fragsim::convex_overlap_area(c.data(), static_cast<int>(c.size()), a.data(), static_cast<int>(a.size()));
  const double smaller = std::min(area_a, area_c);
  // Round-off floor: coordinates carry a relative error ~1e-16, so any area computed from them
  // is uncertain by ~1e-16 |coordinate| * perimeter (matters for slivers far from the origin).
  double extent = 0, magnitude = 0;
  for (const std::vector<fragsim::Vec2>* p : {&a, static_cast<const std::vector<fragsim::Vec2>*>(&c)})
    for (const auto& v : *p) {
      extent = std::max(extent, (v - (*p)[0]).norm());
      magnitude = std::max(magnitude, v.norm());
    }
  const double floor = 1e-14 * magnitude * extent * 24;
  check(std::isfinite(ac) && std::isfinite(ca), "area is not finite");
  check(ac >= 0 && ca >= 0, "negative area");
  check(ac <= smaller * (1 + 1e-9) + floor, "area above the smaller polygon's");
  const double scale = std::max(area_a, area_c);
  check(std::abs(ac - ca) <= 1e-9 * scale + floor, "area not symmetric");
  const auto pa = fragsim::polygon_properties(a, 1, 1), pc = fragsim::polygon_properties(c, 1, 1);
  check_lanes(a, c, pa.centroid, pc.centroid, fragsim::kTouchingDepthFraction * std::sqrt(smaller),
              fragsim::kTouchingAreaFraction * smaller);
  fragsim::Contact contact;
  if (fragsim::compute_contact(a.data(), static_cast<int>(a.size()), pa.centroid, pa.equal_area_diameter, c.data(),
                               static_cast<int>(c.size()), pc.centroid, pc.equal_area_diameter, smaller, 1e10,
                               &contact)) {
    check(std::isfinite(contact.force) && contact.force >= 0, "contact force not finite");
    check(std::isfinite(contact.normal.x()) && std::isfinite(contact.normal.y()), "contact normal not finite");
    check(std::abs(contact.normal.norm() - 1) < 1e-9, "contact normal not a unit vector");
    check(std::isfinite(contact.point.x()) && std::isfinite(contact.point.y()), "contact point not finite");
  }
  return 0;
}
