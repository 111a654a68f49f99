// SPDX-License-Identifier: GPL-3.0-or-later
// Acceptance test of sim/clip.h: the clipper's overlap area agrees with CGAL's exact polygon
// intersection (exact predicates and exact constructions, so the reference is the true area of
// the double-precision input polygons) to within 1e-9 of the smaller polygon's area, on 10^4
// random convex pairs that include the degenerate configurations of a lattice: shared sides,
// vertices on edges, identical and nested polygons (docs/model.md#contacts).
#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iterator>
#include <string>
#include <vector>

#include "sim/clip.h"
#include "sim/lattice.h"
#include "sim/model.h"
#include "sim/polygon.h"
#include "test_random.h"

namespace fragsim {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using ExactPolygon = CGAL::Polygon_2<Kernel>;
using ExactPolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;
using Polygon = std::vector<Vec2>;

constexpr double kTolerance = 1e-9;  // of the smaller polygon's area (the acceptance criterion)

ExactPolygon to_exact(const Polygon& p) {
  ExactPolygon e;
  for (const Vec2& v : p) e.push_back(Kernel::Point_2(v.x(), v.y()));  // doubles convert exactly
  return e;
}

// Exact area of the intersection of the input polygons (as given in doubles), rounded once.
double exact_intersection_area(const Polygon& a, const Polygon& b) {
  std::vector<ExactPolygonWithHoles> parts;
  CGAL::intersection(to_exact(a), to_exact(b), std::back_inserter(parts));
  Kernel::FT total = 0;
  for (const auto& part : parts) {
    total += part.outer_boundary().area();
    for (auto hole = part.holes_begin(); hole != part.holes_end(); ++hole) total += hole->area();  // holes are CW
  }
  return CGAL::to_double(total);
}

// Rounds to a multiple of 2^-20: sums and midpoints of such coordinates (|x| < 2^10) are exact.
double dyadic(double x) { return std::ldexp(std::round(std::ldexp(x, 20)), -20); }

bool strictly_convex_ccw(const Polygon& p) {
  const ExactPolygon e = to_exact(p);
  return e.is_simple() && e.is_convex() && e.orientation() == CGAL::COUNTERCLOCKWISE && [&e] {
    // is_convex accepts collinear vertices; reject them so every vertex is a corner.
    const int n = static_cast<int>(e.size());
    for (int k = 0; k < n; ++k)
      if (CGAL::orientation(e[k], e[(k + 1) % n], e[(k + 2) % n]) != CGAL::LEFT_TURN) return false;
    return true;
  }();
}

// Random convex polygon: 3..12 points at sorted random parameter angles on an ellipse with
// random centre, radii and tilt. Angular gaps are at least 0.15 of the mean so no vertex is
// nearly collinear with its neighbours. Optionally snapped to the dyadic grid.
Polygon random_convex(TestRandom& rng, const Vec2& centre, double size, bool snap) {
  for (;;) {
    const int n = rng.integer(3, 12);
    const double rx = size * rng.uniform(0.3, 1.0), ry = size * rng.uniform(0.3, 1.0);
    const double tilt = rng.uniform(0, M_PI);
    std::vector<double> gaps(n);
    double total = 0;
    for (double& g : gaps) total += (g = rng.uniform(0.15, 1.0));
    double angle = rng.uniform(0, 2 * M_PI);
    Polygon p;
    for (int k = 0; k < n; ++k) {
      Vec2 v = centre + rotate(Vec2(rx * std::cos(angle), ry * std::sin(angle)), std::cos(tilt), std::sin(tilt));
      if (snap) v = Vec2(dyadic(v.x()), dyadic(v.y()));
      p.push_back(v);
      angle += 2 * M_PI * gaps[k] / total;
    }
    if (strictly_convex_ccw(p)) return p;
  }
}

Vec2 centroid_of(const Polygon& p) { return polygon_properties(p, 1, 1).centroid; }

// Reflection of p across the line through a and b, reversed to stay CCW; the vertices a and b
// themselves are copied, so the two polygons share that side exactly.
Polygon mirrored(const Polygon& p, int edge) {
  const int n = static_cast<int>(p.size());
  const Vec2 a = p[edge], b = p[(edge + 1) % n];
  const Vec2 d = (b - a).normalized();
  Polygon out;
  for (int k = n - 1; k >= 0; --k) {
    if (k == edge || k == (edge + 1) % n) {
      out.push_back(p[k]);
      continue;
    }
    const Vec2 r = p[k] - a;
    out.push_back(a + 2 * r.dot(d) * d - r);
  }
  return out;
}

Polygon scaled(const Polygon& p, const Vec2& centre, double factor) {
  Polygon out;
  for (const Vec2& v : p) out.push_back(centre + factor * (v - centre));
  return out;
}

Polygon translated(const Polygon& p, const Vec2& shift) {
  Polygon out;
  for (const Vec2& v : p) out.push_back(v + shift);
  return out;
}

enum Category {
  kGeneric,         // independent random polygons near each other: overlapping or disjoint
  kSharedSide,      // B = A mirrored across one of its sides: touching, exact area 0
  kNearShared,      // the mirror image pushed in or out by ~1e-9 .. 1e-6: slivers
  kVertexOnEdge,    // a vertex of B exactly on an edge of A (dyadic coordinates)
  kVertexOnVertex,  // B shares a vertex with A
  kIdentical,       // B = A
  kContained,       // B = A scaled about its centroid by 0.1 .. 0.95
  kNestedAtVertex,  // B = A scaled about one of its vertices: nested, collinear partial sides
  kLarge,           // A and B of very different sizes
  kFar,             // generic pairs ~1000 cm from the origin (fragments that have flown far)
  kCategoryCount
};
const char* kCategoryName[kCategoryCount] = {"generic",          "shared side", "near shared", "vertex on edge",
                                             "vertex on vertex", "identical",   "contained",   "nested at vertex",
                                             "large/small",      "far"};
// 10^4 pairs in all.
const int kCategoryPairs[kCategoryCount] = {2500, 1500, 1000, 1000, 500, 500, 1000, 500, 1000, 500};

struct Pair {
  Polygon a, b;
};

Pair make_test_pair(TestRandom& rng, Category category) {
  const Vec2 origin(rng.uniform(-5, 5), rng.uniform(-5, 5));
  switch (category) {
    case kGeneric: {
      Polygon a = random_convex(rng, origin, 1.0, false);
      Polygon b = random_convex(rng, origin + Vec2(rng.uniform(-2, 2), rng.uniform(-2, 2)), 1.0, false);
      return {a, b};
    }
    case kSharedSide: {
      Polygon a = random_convex(rng, origin, 1.0, false);
      return {a, mirrored(a, rng.integer(0, static_cast<int>(a.size()) - 1))};
    }
    case kNearShared: {
      Polygon a = random_convex(rng, origin, 1.0, false);
      const int edge = rng.integer(0, static_cast<int>(a.size()) - 1);
      const Vec2 d = (a[(edge + 1) % a.size()] - a[edge]).normalized();
      const double depth = std::pow(10.0, rng.uniform(-9, -6)) * (rng.uniform() < 0.5 ? -1 : 1);
      return {a, translated(mirrored(a, edge), depth * perp(d))};  // +perp: into A
    }
    case kVertexOnEdge: {
      Polygon a = random_convex(rng, origin, 1.0, true);
      const int edge = rng.integer(0, static_cast<int>(a.size()) - 1);
      const Vec2 m = 0.5 * (a[edge] + a[(edge + 1) % a.size()]);  // exact: dyadic coordinates
      Polygon b = random_convex(rng, Vec2::Zero(), 1.0, true);
      const int k = rng.integer(0, static_cast<int>(b.size()) - 1);
      const Vec2 shift = m - b[k];  // exact: dyadic, small
      return {a, translated(b, shift)};
    }
    case kVertexOnVertex: {
      Polygon a = random_convex(rng, origin, 1.0, true);
      Polygon b = random_convex(rng, Vec2::Zero(), 1.0, true);
      const Vec2 shift =
          a[rng.integer(0, static_cast<int>(a.size()) - 1)] - b[rng.integer(0, static_cast<int>(b.size()) - 1)];
      return {a, translated(b, shift)};
    }
    case kIdentical: {
      Polygon a = random_convex(rng, origin, 1.0, false);
      return {a, a};
    }
    case kContained: {
      Polygon a = random_convex(rng, origin, 1.0, false);
      return {a, scaled(a, centroid_of(a), rng.uniform(0.1, 0.95))};
    }
    case kNestedAtVertex: {
      Polygon a = random_convex(rng, origin, 1.0, true);
      const Vec2 v = a[rng.integer(0, static_cast<int>(a.size()) - 1)];
      Polygon b = scaled(a, v, 0.5);  // halving dyadic offsets is exact: B's sides through v lie on A's
      return {a, b};
    }
    case kLarge: {
      Polygon a = random_convex(rng, origin, 3.0, false);
      Polygon b = random_convex(rng, origin + Vec2(rng.uniform(-3, 3), rng.uniform(-3, 3)), 0.1, false);
      return {a, b};
    }
    case kFar: {
      const Vec2 far = origin + Vec2(rng.uniform(-1000, 1000), rng.uniform(-1000, 1000));
      Polygon a = random_convex(rng, far, 1.0, false);
      Polygon b = random_convex(rng, far + Vec2(rng.uniform(-2, 2), rng.uniform(-2, 2)), 1.0, false);
      return {a, b};
    }
    default:
      return {};
  }
}

struct Statistics {
  int pairs = 0, overlapping = 0, touching_reported_zero = 0;
  double worst = 0;
};

TEST(ClipCgal, AreaMatchesExactIntersection) {
  TestRandom rng(20240611);
  Statistics stats[kCategoryCount];
  double worst = 0;
  std::string worst_where;
  double cgal_seconds = 0, clip_seconds = 0;
  int total_pairs = 0;
  for (int category = 0; category < kCategoryCount; ++category) {
    for (int trial = 0; trial < kCategoryPairs[category]; ++trial) {
      const Pair pair = make_test_pair(rng, static_cast<Category>(category));
      const Polygon &a = pair.a, &b = pair.b;
      ASSERT_TRUE(strictly_convex_ccw(a)) << kCategoryName[category] << " " << trial;
      ASSERT_TRUE(strictly_convex_ccw(b)) << kCategoryName[category] << " " << trial;
      const double smaller = std::min(polygon_properties(a, 1, 1).area, polygon_properties(b, 1, 1).area);

      auto t0 = std::chrono::steady_clock::now();
      const double exact = exact_intersection_area(a, b);
      auto t1 = std::chrono::steady_clock::now();
      const double ab = convex_overlap_area(a.data(), static_cast<int>(a.size()), b.data(), static_cast<int>(b.size()));
      const double ba = convex_overlap_area(b.data(), static_cast<int>(b.size()), a.data(), static_cast<int>(a.size()));
      auto t2 = std::chrono::steady_clock::now();
      cgal_seconds += std::chrono::duration<double>(t1 - t0).count();
      clip_seconds += std::chrono::duration<double>(t2 - t1).count();
      ++total_pairs;

      const double error = std::max(std::abs(ab - exact), std::abs(ba - exact)) / smaller;
      Statistics& s = stats[category];
      ++s.pairs;
      s.overlapping += exact > 0;
      s.touching_reported_zero += exact == 0 && ab == 0 && ba == 0;
      s.worst = std::max(s.worst, error);
      if (error > worst) {
        worst = error;
        worst_where = std::string(kCategoryName[category]) + " #" + std::to_string(trial);
      }
      EXPECT_LE(error, kTolerance) << kCategoryName[category] << " #" << trial << ": exact " << exact << ", clip(A,B) "
                                   << ab << ", clip(B,A) " << ba << ", smaller area " << smaller;
      // The overlap polygon itself has the same area (up to round-off) and is counter-clockwise.
      Vec2 buffer[2 * kMaxPolygonVertices + 2];
      const int n =
          convex_intersection(a.data(), static_cast<int>(a.size()), b.data(), static_cast<int>(b.size()), buffer);
      if (n > 0) {
        EXPECT_LE(std::abs(polygon_signed_area(buffer, n) - exact), kTolerance * smaller)
            << kCategoryName[category] << " #" << trial;
      } else {
        EXPECT_LE(exact, kTolerance * smaller) << kCategoryName[category] << " #" << trial << ": empty intersection";
      }
    }
  }
  for (int category = 0; category < kCategoryCount; ++category) {
    const Statistics& s = stats[category];
    std::printf(
        "[ clip/cgal ] %-16s %5d pairs, %5d with exact area > 0, %5d exact-zero pairs reported 0, worst "
        "relative error %.3g\n",
        kCategoryName[category], s.pairs, s.overlapping, s.touching_reported_zero, s.worst);
  }
  std::printf("[ clip/cgal ] %d pairs: worst |clip - exact| / min area = %.3g (%s); CGAL %.2f s, clipper %.4f s\n",
              total_pairs, worst, worst_where.c_str(), cgal_seconds, clip_seconds);
  RecordProperty("pairs", total_pairs);
  RecordProperty("worst_relative_error", std::to_string(worst));
  RecordProperty("cgal_seconds", std::to_string(cgal_seconds));
  EXPECT_EQ(total_pairs, 10000);
  // Each kind of configuration must be what its name says (else the test checks less than it
  // claims): shared sides and vertex contacts are exactly touching or overlapping as built.
  EXPECT_EQ(stats[kSharedSide].overlapping, 0) << "mirrored pairs must touch exactly";
  EXPECT_EQ(stats[kIdentical].overlapping, stats[kIdentical].pairs);
  EXPECT_EQ(stats[kContained].overlapping, stats[kContained].pairs);
  EXPECT_GT(stats[kGeneric].overlapping, stats[kGeneric].pairs / 10);
  EXPECT_LT(stats[kGeneric].overlapping, stats[kGeneric].pairs * 9 / 10);
}

// Neighbours pressed into each other, clipped as the simulator clips them: starting from the
// edge on their common side (first_edge), where the clipper skips the edges of B that a thin
// overlap cannot reach (sim/clip.cpp). B is A mirrored across a side, turned about the side's
// midpoint by up to 0.05 rad and pushed into A by 1e-9 .. 0.5 of A's size (log-uniform): from
// slivers, where the skip applies, to overlaps that reach B's far edges, where it must not.
TEST(ClipCgal, PressedNeighboursFromTheCommonSideMatchExactIntersection) {
  TestRandom rng(20261213);
  double worst = 0;
  int overlapping = 0, deep = 0;
  const int kPairs = 3000;
  for (int trial = 0; trial < kPairs; ++trial) {
    const Polygon a = random_convex(rng, Vec2(rng.uniform(-5, 5), rng.uniform(-5, 5)), 1.0, false);
    const int n = static_cast<int>(a.size());
    const int edge = rng.integer(0, n - 1);
    const Vec2 p = a[edge], q = a[(edge + 1) % n];
    const Vec2 mid = 0.5 * (p + q), inward = perp((q - p).normalized());  // into A
    const double angle = rng.uniform(-0.05, 0.05), depth = std::pow(10.0, rng.uniform(-9, std::log10(0.5)));
    const Polygon image = mirrored(a, edge);
    Polygon b;
    for (const Vec2& v : image) {
      const Vec2 r = v - mid;
      b.push_back(
          mid +
          Vec2(std::cos(angle) * r.x() - std::sin(angle) * r.y(), std::sin(angle) * r.x() + std::cos(angle) * r.y()) +
          depth * inward);
    }
    ASSERT_TRUE(strictly_convex_ccw(b)) << trial;
    // The common side is B's edge from (the image of) q to p, and A's edge `edge`.
    int b_edge = -1;
    for (int k = 0; k < n; ++k)
      if (image[k] == q && image[(k + 1) % n] == p) b_edge = k;
    ASSERT_GE(b_edge, 0) << trial;
    const double smaller = std::min(polygon_properties(a, 1, 1).area, polygon_properties(b, 1, 1).area);
    const double exact = exact_intersection_area(a, b);
    ConvexOverlap ab, ba;
    convex_overlap(a.data(), n, b.data(), n, &ab, 0, b_edge);
    convex_overlap(b.data(), n, a.data(), n, &ba, 0, edge);
    const double error = std::max(std::abs(ab.area - exact), std::abs(ba.area - exact)) / smaller;
    worst = std::max(worst, error);
    // The contact law's inputs against a clip in another order, from B's far edge (A mostly lies
    // inside that edge's half-plane, so the first clip leaves it whole and nothing is skipped):
    // the same crossings, to round-off of the coordinates.
    ConvexOverlap full;
    convex_overlap(a.data(), n, b.data(), n, &full, 0, (b_edge + n / 2) % n);
    EXPECT_EQ(ab.crossing_count, full.crossing_count) << "#" << trial;
    const double scale = 1e-12 * (1 + a[0].norm());
    if (ab.crossing_count == 2 && full.crossing_count == 2) {
      EXPECT_LE((ab.first_crossing - full.first_crossing).norm(), scale) << "#" << trial;
      EXPECT_LE((ab.second_crossing - full.second_crossing).norm(), scale) << "#" << trial;
    }
    EXPECT_LE((ab.chord_sum - full.chord_sum).norm(), 4 * scale) << "#" << trial;
    overlapping += exact > 0;
    deep += exact > 0.1 * smaller;
    EXPECT_LE(error, kTolerance) << "#" << trial << ": depth " << depth << ", angle " << angle << ", exact " << exact
                                 << ", clip(A,B) " << ab.area << ", clip(B,A) " << ba.area;
  }
  std::printf(
      "[ clip/cgal ] pressed neighbours: %d pairs, %d overlapping, %d by more than 0.1 of the smaller area, "
      "worst relative error %.3g\n",
      kPairs, overlapping, deep, worst);
  // The sample covers both regimes: every pair overlaps, and ~7 % by more than a tenth.
  EXPECT_GT(overlapping, kPairs / 2);
  EXPECT_GT(deep, kPairs / 20);
}

TEST(ClipCgal, LatticeNeighboursHaveZeroExactOverlap) {
  // Bonded pairs of a real lattice touch along their common side: compare the clipper with
  // the exact area of the cells as built (CGAL's circumcentres are rounded, so it need not be 0).
  const Tessellation t = build_lattice(LatticeDef{});
  double worst = 0, largest_exact = 0;
  int nonzero_clip = 0;
  for (const auto& side : t.sides) {
    const Polygon &a = t.cells[side.i], &b = t.cells[side.j];
    const double exact = exact_intersection_area(a, b);
    const double clip = convex_overlap_area(a.data(), static_cast<int>(a.size()), b.data(), static_cast<int>(b.size()));
    const double smaller = std::min(polygon_properties(a, 1, 1).area, polygon_properties(b, 1, 1).area);
    worst = std::max(worst, std::abs(clip - exact) / smaller);
    largest_exact = std::max(largest_exact, exact / smaller);
    nonzero_clip += clip != 0;
    EXPECT_LE(std::abs(clip - exact), kTolerance * smaller);
  }
  std::printf(
      "[ clip/cgal ] paper disc: %zu bonded pairs, worst relative error %.3g, largest exact overlap %.3g of "
      "the smaller area, %d pairs with clip area != 0\n",
      t.sides.size(), worst, largest_exact, nonzero_clip);
}

}  // namespace
}  // namespace fragsim
