// SPDX-License-Identifier: GPL-3.0-or-later
// The contact kernel's vector lanes (sim/clip_lanes.h) against the scalar convex_overlap, pair by
// pair and bit for bit, on 11,000 random pairs and 500 constructed ones: pressed neighbours (the
// pairs the lanes are for, as a lattice makes them: a polygon and its mirror image across a
// common side, pushed together, turned and slid a little), pairs the lanes must leave to the
// scalar code or get right anyway (generic overlaps, disjoint and far pairs, polygons of up to
// 12 vertices, NaN), pressed pairs whose B has fewer vertices than A, and pressed pairs with a
// zero-length segment for the clipper to drop.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "sim/clip.h"
#include "sim/clip_lanes.h"
#include "sim/vec2.h"
#include "test_random.h"

namespace fragsim {
namespace {

using Polygon = std::vector<Vec2>;

// Convex CCW polygon of 3..max_n vertices on a tilted ellipse, angular gaps >= 0.15 of the mean.
Polygon random_convex(TestRandom& rng, const Vec2& centre, double size, int max_n) {
  const int n = rng.integer(3, max_n);
  const double rx = size * rng.uniform(0.4, 1.0), ry = size * rng.uniform(0.4, 1.0);
  const double tilt = rng.uniform(0, M_PI);
  std::vector<double> gaps(n);
  double total = 0;
  for (double& g : gaps) total += (g = rng.uniform(0.15, 1.0));
  double angle = rng.uniform(0, 2 * M_PI);
  Polygon p;
  for (int k = 0; k < n; ++k) {
    p.push_back(centre + rotate(Vec2(rx * std::cos(angle), ry * std::sin(angle)), std::cos(tilt), std::sin(tilt)));
    angle += 2 * M_PI * gaps[k] / total;
  }
  return p;
}

struct TestPair {
  Polygon a, b;
  int first_edge;  // of b
};

// b = a mirrored across a's edge `edge` (CCW again), pressed into a by `depth`, turned by `turn`
// about the side's midpoint and slid along it by `slide`; b's edge on the common side first.
TestPair pressed_pair(TestRandom& rng, const Polygon& a) {
  const int n = static_cast<int>(a.size());
  const int edge = rng.integer(0, n - 1);
  const Vec2 e0 = a[edge], e1 = a[(edge + 1) % n];
  const Vec2 d = (e1 - e0).normalized();
  Polygon b;
  for (int k = n - 1; k >= 0; --k) {
    const Vec2 r = a[k] - e0;
    b.push_back(e0 + 2 * r.dot(d) * d - r);
  }
  const double size = (e1 - e0).norm();
  const double depth = size * std::pow(10.0, rng.uniform(-6, -1.5));
  const double turn = rng.uniform(-1, 1) * std::pow(10.0, rng.uniform(-5, -2));
  const double slide = size * rng.uniform(-0.05, 0.05);
  const Vec2 mid = 0.5 * (e0 + e1), shift = depth * perp(d) + slide * d;
  for (Vec2& v : b) v = mid + rotate(v - mid, std::cos(turn), std::sin(turn)) + shift;
  return {a, b, (2 * n - 2 - edge) % n};  // a[edge + 1] -> a[edge] is b's edge n - 2 - edge
}

// A pressed pair whose overlap has a (nearly) zero-length segment for the clipper to drop: B an
// axis-parallel rectangle pressed into A's top, A with vertices on the lines of B's two side
// edges or just inside them (dyadic coordinates: the side values are exact), both turned by a
// multiple of 90 degrees and moved (exactly), A's list started anywhere.
TestPair pair_with_a_zero_length_segment(TestRandom& rng) {
  auto dyadic = [&](double lo, double hi) { return std::ldexp(std::round(std::ldexp(rng.uniform(lo, hi), 6)), -6); };
  const double left = dyadic(0.5, 1.5), right = left + dyadic(0.5, 1.5), width = right + dyadic(0.5, 1.5);
  const double depth = std::ldexp(1.0, -rng.integer(4, 20));
  // On the side lines or within the clipper's duplicate tolerance inside them (1e-13 of A's
  // extent, here ~2^-41): exact duplicates change nothing when dropped, near ones the round-off.
  auto nudge = [&] { return rng.uniform() < 0.3 ? 0.0 : std::ldexp(1.0, -rng.integer(44, 50)); };
  Polygon a{{0, 0}, {width, 0}, {width, 1}, {right - nudge(), 1}, {left + nudge(), 1}, {0, 1}};
  if (rng.uniform() < 0.5) a[3].y() = a[4].y() = 1 - depth / 2;  // the vertices inside B
  Polygon b{{left, 1 - depth}, {right, 1 - depth}, {right, 3}, {left, 3}};
  const int quarter = rng.integer(0, 3), start = rng.integer(0, 5);
  const Vec2 shift(std::ldexp(rng.integer(-64, 64), -3), std::ldexp(rng.integer(-64, 64), -3));
  auto place = [&](Vec2 v) {
    for (int k = 0; k < quarter; ++k) v = Vec2(-v.y(), v.x());
    return v + shift;
  };
  Polygon a_placed, b_placed;
  for (int k = 0; k < 6; ++k) a_placed.push_back(place(a[(start + k) % 6]));
  for (const Vec2& v : b) b_placed.push_back(place(v));
  return {a_placed, b_placed, 0};
}

// A pressed pair whose B has fewer vertices than A: one or two of B's vertices off the common
// side removed (B stays convex), its first edge renumbered.
TestPair pressed_pair_fewer_in_b(TestRandom& rng, const Polygon& a) {
  TestPair p = pressed_pair(rng, a);
  for (int removals = rng.integer(1, 2); removals > 0 && p.b.size() > 4; --removals) {
    const int n = static_cast<int>(p.b.size());
    const int k = p.first_edge, k1 = (k + 1) % n;
    int r = rng.integer(0, n - 1);
    while (r == k || r == k1) r = (r + 1) % n;
    p.b.erase(p.b.begin() + r);
    if (r < k) --p.first_edge;
  }
  return p;
}

struct Reference {
  ConvexOverlap overlap;
  bool overlaps;
};

bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }
bool same_bits(const Vec2& x, const Vec2& y) { return same_bits(x.x(), y.x()) && same_bits(x.y(), y.y()); }
bool same_overlap(const ConvexOverlap& x, const ConvexOverlap& y) {
  return same_bits(x.area, y.area) && same_bits(x.centroid, y.centroid) && x.crossing_count == y.crossing_count &&
         same_bits(x.first_crossing, y.first_crossing) && same_bits(x.second_crossing, y.second_crossing) &&
         same_bits(x.chord_sum, y.chord_sum) && same_bits(x.b_normal_sum, y.b_normal_sum) &&
         same_bits(x.b_moment, y.b_moment);
}

struct Tally {
  int pairs = 0, taken = 0, differ = 0, overlapping = 0;
};

// Runs the pairs through the lanes eight at a time and compares each lane taken with
// convex_overlap; counts what was taken.
Tally compare(const std::vector<TestPair>& pairs) {
  std::vector<Vec2> base;
  std::vector<int64_t> a_begin, b_begin;
  for (const TestPair& p : pairs) {
    a_begin.push_back(static_cast<int64_t>(base.size()));
    base.insert(base.end(), p.a.begin(), p.a.end());
    b_begin.push_back(static_cast<int64_t>(base.size()));
    base.insert(base.end(), p.b.begin(), p.b.end());
  }
  Tally tally;
  const double tolerance = 1e-10 * 0.01;
  for (size_t first = 0; first < pairs.size(); first += kOverlapLanes) {
    OverlapBatch batch;
    batch.used = static_cast<int>(std::min<size_t>(kOverlapLanes, pairs.size() - first));
    for (int lane = 0; lane < batch.used; ++lane) {
      const TestPair& p = pairs[first + lane];
      batch.a_begin[lane] = a_begin[first + lane];
      batch.na[lane] = static_cast<int64_t>(p.a.size());
      batch.b_begin[lane] = b_begin[first + lane];
      batch.nb[lane] = static_cast<int64_t>(p.b.size());
      batch.first_edge[lane] = p.first_edge;
      batch.first_edge_reach[lane] = edge_reach(p.b.data(), static_cast<int>(p.b.size()), p.first_edge);
      batch.area_tolerance[lane] = tolerance;
    }
    ConvexOverlap got[kOverlapLanes];
    bool got_overlaps[kOverlapLanes];
    const unsigned done = convex_overlap_lanes(base.data(), batch, got, got_overlaps);
    for (int lane = 0; lane < batch.used; ++lane) {
      const TestPair& p = pairs[first + lane];
      ConvexOverlap want;
      const bool want_overlaps =
          convex_overlap(p.a.data(), static_cast<int>(p.a.size()), p.b.data(), static_cast<int>(p.b.size()), &want,
                         tolerance, p.first_edge, false, batch.first_edge_reach[lane]);
      ++tally.pairs;
      if (!(done >> lane & 1)) continue;
      ++tally.taken;
      tally.overlapping += want_overlaps;
      if (want_overlaps != got_overlaps[lane] || !same_overlap(want, got[lane])) {
        if (tally.differ < 5)
          ADD_FAILURE() << "pair " << first + lane << ": area " << want.area << " (scalar) against " << got[lane].area
                        << ", crossings " << want.crossing_count << " against " << got[lane].crossing_count;
        ++tally.differ;
      }
    }
  }
  return tally;
}

TEST(ClipLanes, MatchesTheScalarClipperBitForBit) {
  if (!lanes_available()) GTEST_SKIP() << "this CPU has no AVX-512: the lanes take no pair";
  TestRandom rng(20261222);
  // 10^4 random pairs: 7000 pressed neighbours of 3..8 vertices, 1000 of up to 12 (the lanes take A of
  // at most 8), 1000 generic pairs near each other (most not thin: left to scalar; the first
  // edge at random), 500 far from the origin, 500 with a NaN coordinate; then 500 constructed
  // pressed pairs with a (nearly) zero-length segment and 1000 pressed pairs whose B has one or
  // two vertices fewer than A.
  std::vector<TestPair> pressed, wide, generic;
  for (int k = 0; k < 7000; ++k)
    pressed.push_back(pressed_pair(rng, random_convex(rng, Vec2(rng.uniform(-50, 50), rng.uniform(-50, 50)), 0.6, 8)));
  for (int k = 0; k < 1000; ++k) wide.push_back(pressed_pair(rng, random_convex(rng, Vec2::Zero(), 0.6, 12)));
  for (int k = 0; k < 2000; ++k) {
    const Vec2 centre = k < 1500 ? Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5))
                                 : Vec2(rng.uniform(-1000, 1000), rng.uniform(-1000, 1000));
    TestPair p{random_convex(rng, centre, 1.0, 8),
               random_convex(rng, centre + Vec2(rng.uniform(-1.5, 1.5), rng.uniform(-1.5, 1.5)), 1.0, 8), 0};
    p.first_edge = rng.integer(0, static_cast<int>(p.b.size()) - 1);
    if (k >= 1000 && k < 1500) p.a[rng.integer(0, static_cast<int>(p.a.size()) - 1)].x() = NAN;
    generic.push_back(p);
  }
  std::vector<TestPair> zero_length, fewer_in_b;
  for (int k = 0; k < 500; ++k) zero_length.push_back(pair_with_a_zero_length_segment(rng));
  for (int k = 0; k < 1000; ++k)
    fewer_in_b.push_back(pressed_pair_fewer_in_b(rng, random_convex(rng, Vec2::Zero(), 0.6, 8)));
  const Tally t_pressed = compare(pressed), t_wide = compare(wide), t_generic = compare(generic);
  const Tally t_zero = compare(zero_length), t_fewer = compare(fewer_in_b);
  EXPECT_EQ(t_pressed.differ + t_wide.differ + t_generic.differ + t_zero.differ + t_fewer.differ, 0);
  // The lanes must really take the pressed neighbours, or this test compares nothing: every one
  // that the scalar clipper takes through its thin path (clip.cpp: B of more than 3 vertices, A's
  // deepest vertex past B's first edge at most half as deep as B's other vertices), for A of at
  // most 8 vertices and overlaps of at most two crossings (with more, the scalar code also takes
  // the area's gradient). Measured: 5866 of the 7000 (1096 have a triangle B; 38, slid along the
  // side, have four crossings).
  auto thin_path = [](const std::vector<TestPair>& pairs) {
    int count = 0;
    for (const TestPair& p : pairs) {
      const int nb = static_cast<int>(p.b.size());
      const Vec2 e0 = p.b[p.first_edge], d = p.b[(p.first_edge + 1) % nb] - e0;
      double deepest = -INFINITY;
      for (const Vec2& v : p.a) deepest = std::max(deepest, cross(d, v - e0));
      const double reach = edge_reach(p.b.data(), nb, p.first_edge);
      ConvexOverlap overlap;
      convex_overlap(p.a.data(), static_cast<int>(p.a.size()), p.b.data(), nb, &overlap, 0, p.first_edge, false, reach);
      count += p.a.size() <= 8 && nb > 3 && reach > 0 && 2 * deepest <= reach && overlap.crossing_count <= 2;
    }
    return count;
  };
  EXPECT_EQ(t_pressed.taken, thin_path(pressed));
  EXPECT_GT(t_pressed.taken, 5000);
  EXPECT_EQ(t_pressed.overlapping, t_pressed.taken);
  // Up to 12 vertices: A of more than 8 goes to scalar (measured: 505 of 1000 taken).
  EXPECT_EQ(t_wide.taken, thin_path(wide));
  // B with fewer vertices than A, as most bonded pairs have (measured: 845 of 1000 taken).
  EXPECT_EQ(t_fewer.taken, thin_path(fewer_in_b));
  EXPECT_GT(t_fewer.taken, 700);
  // The constructed ones are all thin with two crossings: taken (measured: all 500; with the
  // lanes' dropping of short segments skipped, 342 of them differ).
  EXPECT_EQ(t_zero.taken, t_zero.pairs);
  // Generic pairs: the lanes take the thin ones and the empty ones, not the others and not NaN
  // (measured 212 of 2000, 35 of them overlapping).
  EXPECT_GT(t_generic.taken, 0);
  EXPECT_LT(t_generic.taken, t_generic.pairs / 4);
}

TEST(ClipLanes, SwitchedOffTakesNothing) {
  set_lanes_enabled(false);
  const Polygon a{{0, 0}, {1, 0}, {1, 1}, {0, 1}}, b{{0, 0.99}, {1, 0.99}, {1, 2}, {0, 2}};
  std::vector<Vec2> base(a);
  base.insert(base.end(), b.begin(), b.end());
  OverlapBatch batch;
  batch.used = 1;
  batch.na[0] = batch.nb[0] = 4;
  batch.b_begin[0] = 4;
  batch.first_edge_reach[0] = edge_reach(b.data(), 4, 0);
  ConvexOverlap out[kOverlapLanes];
  bool overlaps[kOverlapLanes];
  EXPECT_EQ(convex_overlap_lanes(base.data(), batch, out, overlaps), 0u);
  EXPECT_FALSE(lanes_enabled());
  set_lanes_enabled(true);
  EXPECT_EQ(lanes_enabled(), lanes_available());
  if (lanes_available()) {
    ASSERT_EQ(convex_overlap_lanes(base.data(), batch, out, overlaps), 1u);
    EXPECT_TRUE(overlaps[0]);
    EXPECT_NEAR(out[0].area, 0.01, 1e-15);  // the strip 0.99 <= y <= 1
  }
}

}  // namespace
}  // namespace fragsim
