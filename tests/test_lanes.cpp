// SPDX-License-Identifier: GPL-3.0-or-later
// The beams' vector lanes (sim/beam_lanes.h) against the scalar evaluate_beam, breaking_ratio and
// counted_ratio (sim/beam.h), beam by beam and bit for bit, on 10^4 random beams: bonded
// neighbours stretched, compressed and bent as in a vibrating solid (the beams the lanes are
// for), beams near their breaking threshold, polygons turned far together or apart, bending past
// the small-angle arctangent, broken beams, far positions and NaN. The Gear lanes
// (sim/gear_lanes.h) against gear.h's loops, and the geometry lanes (sim/geometry_lanes.h)
// against the scalar geometry, and the separation lanes (sim/separation_lanes.h) against
// separated_scalar. (The contact lanes have their own file, test_clip_lanes.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <vector>

#include "sim/beam.h"
#include "sim/beam_lanes.h"
#include "sim/contact.h"
#include "sim/gear_lanes.h"
#include "sim/geometry_lanes.h"
#include "sim/model.h"
#include "sim/separation_lanes.h"
#include "test_random.h"

namespace fragsim {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// Beams b, each between its own polygons 2b and 2b + 1, and the kernel's inputs and outputs.
struct BeamSet {
  std::vector<double> x, y, phi, cos_phi, sin_phi;
  std::vector<int> beam_i, beam_j;
  std::vector<BeamConstants> constants;
  std::vector<double> length;
  std::vector<Vec2> direction0;
  std::vector<uint8_t> intact;
  std::vector<double> strain, theta_i, theta_j, ratio, energy, force;

  // l0 and psi0 at random; the beam then stretched by `strain`, its direction turned by `turn`,
  // the polygons turned by phi_i and phi_j; the centre of i at `centre`.
  void add(TestRandom& rng, Vec2 centre, double strain0, double turn, double phi_i, double phi_j, bool is_intact) {
    const int b = static_cast<int>(beam_i.size());
    const double l0 = rng.uniform(0.5, 1.5), psi0 = rng.uniform(-M_PI, M_PI);
    const double l = l0 * (1 + strain0), psi = psi0 + turn;
    x.push_back(centre.x()), y.push_back(centre.y());
    x.push_back(centre.x() + l * std::cos(psi)), y.push_back(centre.y() + l * std::sin(psi));
    phi.push_back(phi_i), phi.push_back(phi_j);
    beam_i.push_back(2 * b), beam_j.push_back(2 * b + 1);
    constants.push_back(beam_constants(rng.uniform(1e9, 1e10), l0, rng.uniform(0.3, 1.2)));
    length.push_back(l0);
    direction0.push_back(Vec2(std::cos(psi0), std::sin(psi0)));
    intact.push_back(is_intact);
  }
  // cos and sin per polygon, as the world keeps them; the outputs filled with a sentinel.
  void finish() {
    for (double p : phi) cos_phi.push_back(std::cos(p)), sin_phi.push_back(std::sin(p));
    const size_t m = beam_i.size();
    for (auto* v : {&strain, &theta_i, &theta_j, &ratio, &energy}) v->assign(m, -123.0);
    force.assign(4 * m, -123.0);
  }
  BeamArrays arrays(double t_eps, double t_theta, bool stretch_mode) {
    BeamArrays a;
    a.x = x.data(), a.y = y.data(), a.phi = phi.data(), a.cos_phi = cos_phi.data(), a.sin_phi = sin_phi.data();
    a.beam_i = beam_i.data(), a.beam_j = beam_j.data(), a.constants = constants.data(), a.length = length.data();
    a.direction0 = direction0.data(), a.intact = intact.data();
    a.t_eps = t_eps, a.t_theta = t_theta, a.stretch_mode = stretch_mode;
    a.strain = strain.data(), a.theta_i = theta_i.data(), a.theta_j = theta_j.data(), a.ratio = ratio.data();
    a.energy = energy.data(), a.force = force.data();
    return a;
  }
};

struct Tally {
  int beams = 0, taken = 0, expected = 0, differ = 0, touched = 0, broken = 0;
};

// Runs the lanes over every whole batch from `begin` and compares each beam with the scalar code.
// An intact beam must be taken exactly when the scalar code evaluates it without its slow paths
// and it cannot break: small_angle_atan2's series (x > 0, |y| <= x/8), wrap_angle's fast path and
// a counted ratio below 1. A broken beam must be done too: its force zero, nothing else written.
Tally compare(BeamSet& s, int begin, double t_eps, double t_theta, BreakMode mode) {
  s.finish();
  const BeamArrays a = s.arrays(t_eps, t_theta, mode == BreakMode::kStretch);
  const int batches = (static_cast<int>(s.beam_i.size()) - begin) / kLanes;
  std::vector<uint8_t> done(batches);
  const int64_t count = evaluate_beams_lanes(a, begin, batches, done.data());
  Tally t;
  t.beams = batches * kLanes;
  for (int b = begin; b < begin + batches * kLanes; ++b) {
    const bool lane = done[(b - begin) / kLanes] >> ((b - begin) % kLanes) & 1;
    const double* f = &s.force[4 * b];
    const bool untouched = s.strain[b] == -123.0 && s.theta_i[b] == -123.0 && s.theta_j[b] == -123.0 &&
                           s.ratio[b] == -123.0 && s.energy[b] == -123.0;
    if (!s.intact[b]) {
      ++t.broken;
      const bool zero = same_bits(f[0], 0.0) && same_bits(f[1], 0.0) && same_bits(f[2], 0.0) && same_bits(f[3], 0.0);
      t.differ += !lane || !zero;
      t.touched += !untouched;
      continue;
    }
    const int i = s.beam_i[b], j = s.beam_j[b];
    const Vec2 d(s.x[j] - s.x[i], s.y[j] - s.y[i]);
    const BeamEvaluation e =
        evaluate_beam(s.constants[b], s.length[b], s.direction0[b], d, s.phi[i], s.phi[j], s.cos_phi[i], s.sin_phi[i]);
    const double ratio = counted_ratio(breaking_ratio(e.strain, e.theta_i, e.theta_j, t_eps, t_theta), e.strain, mode);
    const Vec2 u_i = rotate(s.direction0[b], s.cos_phi[i], s.sin_phi[i]);
    const double ay = cross(u_i, d), ax = u_i.dot(d);
    const double theta_j = s.phi[j] - s.phi[i] + e.theta_i;
    const bool expected = ax > 0 && std::abs(ay) <= 0.125 * ax && theta_j >= -M_PI && theta_j <= M_PI && ratio < 1;
    t.expected += expected;
    t.taken += lane;
    if (lane != expected) ++t.differ;
    if (lane) {
      const bool same = same_bits(s.strain[b], e.strain) && same_bits(s.theta_i[b], e.theta_i) &&
                        same_bits(s.theta_j[b], e.theta_j) && same_bits(s.ratio[b], ratio) &&
                        same_bits(s.energy[b], e.energy) && same_bits(f[0], e.force_j.x()) &&
                        same_bits(f[1], e.force_j.y()) && same_bits(f[2], e.torque_j) && same_bits(f[3], e.torque_i);
      if (!same) {
        ++t.differ;
        ADD_FAILURE() << "beam " << b << ": strain " << s.strain[b] << " vs " << e.strain << ", theta_i "
                      << s.theta_i[b] << " vs " << e.theta_i << ", force " << f[0] << " vs " << e.force_j.x();
      }
    } else {
      t.touched += !untouched;  // not taken: only its force slot may have been written
    }
  }
  EXPECT_EQ(count, t.taken);  // the intact beams evaluated
  // Nothing outside the batches.
  for (int b = 0; b < begin; ++b) t.touched += s.strain[b] != -123.0 || s.force[4 * b] != -123.0;
  for (size_t b = begin + batches * kLanes; b < s.beam_i.size(); ++b)
    t.touched += s.strain[b] != -123.0 || s.force[4 * b] != -123.0;
  return t;
}

Vec2 near_origin(TestRandom& rng) { return Vec2(rng.uniform(-50, 50), rng.uniform(-50, 50)); }

TEST(BeamLanes, MatchesTheScalarBeamBitForBit) {
  if (!lanes_available()) GTEST_SKIP() << "this CPU has no AVX-512: the lanes take no beam";
  TestRandom rng(20261222);
  // 10^4 beams (the paper's thresholds, t_eps 0.03 and t_theta 4 degrees): 6000 of a vibrating
  // solid, 1000 near the threshold, 500 turned far together, 500 turned far apart, 500 bent past
  // 1/8 rad, 500 broken, 500 far from the origin, 500 with a NaN.
  const double t_eps = 0.03, t_theta = 4.0 * M_PI / 180;
  BeamSet s;
  for (int k = 0; k < 6000; ++k) {
    const double turn = rng.uniform(-0.03, 0.03);
    s.add(rng, near_origin(rng), rng.uniform(-0.02, 0.02), turn, rng.uniform(-0.03, 0.03), rng.uniform(-0.03, 0.03),
          true);
  }
  for (int k = 0; k < 1000; ++k)
    s.add(rng, near_origin(rng), rng.uniform(0.02, 0.04), 0, rng.uniform(-0.06, 0.06), rng.uniform(-0.06, 0.06), true);
  for (int k = 0; k < 500; ++k) {
    const double turn = rng.uniform(-20, 20);  // the solid's piece turned as a whole
    s.add(rng, near_origin(rng), rng.uniform(-0.01, 0.01), turn, turn + rng.uniform(-0.02, 0.02),
          turn + rng.uniform(-0.02, 0.02), true);
  }
  for (int k = 0; k < 500; ++k) s.add(rng, near_origin(rng), 0.001, 0, rng.uniform(-4, 4), rng.uniform(-4, 4), true);
  for (int k = 0; k < 500; ++k)
    s.add(rng, near_origin(rng), 0.001, rng.uniform(0.12, 0.2) * (k % 2 ? 1 : -1), 0, 0, true);
  for (int k = 0; k < 500; ++k) s.add(rng, near_origin(rng), 0.001, 0.01, 0.01, 0.01, false);
  for (int k = 0; k < 500; ++k)
    s.add(rng, Vec2(rng.uniform(-1e4, 1e4), rng.uniform(-1e4, 1e4)), rng.uniform(-0.02, 0.02), 0.01, 0.01, -0.01, true);
  for (int k = 0; k < 500; ++k) {
    s.add(rng, near_origin(rng), 0.001, 0.01, 0.01, -0.01, true);
    const int b = static_cast<int>(s.beam_i.size()) - 1;
    switch (k % 4) {
      case 0:
        s.x[s.beam_j[b]] = NAN;
        break;
      case 1:
        s.y[s.beam_i[b]] = NAN;
        break;
      case 2:
        s.phi[s.beam_j[b]] = NAN;
        break;
      default:
        s.phi[s.beam_i[b]] = NAN;
        break;  // its cos and sin NaN too
    }
  }
  // Shuffled, so that the batches mix the kinds (beam order does not matter to the lanes).
  const int m = static_cast<int>(s.beam_i.size());
  for (int b = m - 1; b > 0; --b) {
    const int c = rng.integer(0, b);
    std::swap(s.beam_i[b], s.beam_i[c]), std::swap(s.beam_j[b], s.beam_j[c]);
    std::swap(s.constants[b], s.constants[c]), std::swap(s.length[b], s.length[c]);
    std::swap(s.direction0[b], s.direction0[c]), std::swap(s.intact[b], s.intact[c]);
  }
  BeamSet all_mode = s;
  const Tally t = compare(s, 0, t_eps, t_theta, BreakMode::kStretch);
  EXPECT_EQ(t.beams, 10000);
  EXPECT_EQ(t.broken, 500);
  EXPECT_EQ(t.differ, 0);
  EXPECT_EQ(t.touched, 0);
  // The lanes must really take most beams, or this test compares nothing (measured: 7008; 6921
  // in mode "all").
  EXPECT_EQ(t.taken, t.expected);
  EXPECT_GT(t.taken, 6500);
  EXPECT_LT(t.taken, 9000);  // and leave the others (NaN, bent, about to break)
  // Mode "all" (a compressed beam counts too), from an odd first beam (a batch not on 8).
  const Tally u = compare(all_mode, 3, t_eps, t_theta, BreakMode::kAll);
  EXPECT_EQ(u.beams, 9992);
  EXPECT_EQ(u.differ, 0);
  EXPECT_EQ(u.touched, 0);
  EXPECT_EQ(u.taken, u.expected);
  EXPECT_GT(u.taken, 6000);
}

TEST(BeamLanes, SwitchedOffTakesNothing) {
  TestRandom rng(7);
  BeamSet s;
  for (int k = 0; k < kLanes; ++k) s.add(rng, Vec2::Zero(), 0.001, 0.001, 0.001, 0.001, true);
  s.finish();
  uint8_t taken = 0xff;
  set_lanes_enabled(false);
  EXPECT_EQ(evaluate_beams_lanes(s.arrays(0.03, 0.07, true), 0, 1, &taken), -1);
  set_lanes_enabled(true);
  EXPECT_EQ(taken, 0xff);
  EXPECT_EQ(s.strain[0], -123.0);
  EXPECT_EQ(s.force[0], -123.0);
  if (lanes_available()) {
    EXPECT_EQ(evaluate_beams_lanes(s.arrays(0.03, 0.07, true), 0, 1, &taken), kLanes);
    EXPECT_EQ(taken, 0xff);
    EXPECT_NEAR(s.strain[0], 0.001, 1e-12);
  }
}

// A batch of broken beams only: done, forces zero, nothing else written, none evaluated.
TEST(BeamLanes, BrokenBatchZeroesItsForces) {
  if (!lanes_available()) GTEST_SKIP() << "this CPU has no AVX-512: the lanes take no beam";
  TestRandom rng(8);
  BeamSet s;
  for (int k = 0; k < 2 * kLanes; ++k) s.add(rng, Vec2::Zero(), 0.001, 0.001, 0.001, 0.001, k < kLanes);
  s.finish();
  uint8_t done[2] = {0, 0};
  EXPECT_EQ(evaluate_beams_lanes(s.arrays(0.03, 0.07, true), 0, 2, done), kLanes);
  EXPECT_EQ(done[0], 0xff);
  EXPECT_EQ(done[1], 0xff);
  for (int b = kLanes; b < 2 * kLanes; ++b) {
    for (const auto* v : {&s.strain, &s.theta_i, &s.theta_j, &s.ratio, &s.energy}) EXPECT_EQ((*v)[b], -123.0);
    for (int c = 0; c < 4; ++c) EXPECT_TRUE(same_bits(s.force[4 * b + c], 0.0));
  }
}

// gear_predict_lanes and gear_correct_lanes against gear.h's loops, on ranges that start and end
// off a vector's width and on values of every size (and a NaN, an infinity and zeros).
TEST(GearLanes, MatchTheScalarGearBitForBit) {
  if (!lanes_available()) GTEST_SKIP() << "this CPU has no AVX-512: the lanes do no polygon";
  TestRandom rng(11);
  const size_t n = 1000;
  GearArrays r;
  for (auto& a : r) {
    a.resize(n);
    for (double& v : a) v = rng.uniform(-1, 1) * std::pow(10.0, rng.uniform(-12, 12));
  }
  r[3][17] = NAN, r[5][100] = INFINITY, r[1][200] = 0.0, r[2][201] = -0.0;
  std::vector<double> force(n), mass(n);
  for (size_t k = 0; k < n; ++k) force[k] = rng.uniform(-1e9, 1e9), mass[k] = rng.uniform(1e-3, 10);
  struct Range {
    size_t begin, end;
  };
  for (const Range range : {Range{0, n}, Range{3, 997}, Range{5, 12}, Range{0, 7}, Range{8, 16}, Range{500, 500}}) {
    GearArrays lanes = r, scalar = r;
    ASSERT_TRUE(gear_predict_lanes(lanes, range.begin, range.end));
    gear_predict(scalar, range.begin, range.end);
    ASSERT_TRUE(
        gear_correct_lanes(lanes, force.data(), mass.data(), 3.7e-9, kGearCorrector[0], range.begin, range.end));
    gear_correct(scalar, force.data(), mass.data(), 3.7e-9, kGearCorrector[0], range.begin, range.end);
    int differ = 0, changed = 0;
    for (int k = 0; k < 6; ++k)
      for (size_t e = 0; e < n; ++e) {
        differ += !same_bits(lanes[k][e], scalar[k][e]);
        changed += !same_bits(lanes[k][e], r[k][e]);
      }
    EXPECT_EQ(differ, 0) << "range " << range.begin << ".." << range.end;
    // Most of the range's elements change (a check that the loops ran; an addend far below an
    // element's ulp leaves it as it was).
    EXPECT_GE(changed, 3 * static_cast<int>(range.end - range.begin)) << "range " << range.begin << ".." << range.end;
  }
  set_lanes_enabled(false);
  EXPECT_FALSE(gear_predict_lanes(r, 0, n));
  EXPECT_FALSE(gear_correct_lanes(r, force.data(), mass.data(), 1, kGearCorrector[0], 0, n));
  set_lanes_enabled(true);
}

// geometry_lanes against geometry_scalar on 2000 random polygons of 3 to 14 vertices (two
// vectors' worth past 8), turned by any angle, near and far from the origin, a few with a NaN
// vertex; over a range that starts and ends inside the list, so that the vertices around it must
// stay untouched. Their centres often lie outside their boxes: a box that took the lanes past a
// polygon's last vertex (which hold the centre) fails the test.
TEST(GeometryLanes, MatchesTheScalarGeometry) {
  if (!lanes_available()) GTEST_SKIP() << "this CPU has no AVX-512: the lanes do no polygon";
  TestRandom rng(12);
  const int n = 2000;
  std::vector<double> x(n), y(n), phi(n);
  std::vector<int> begin{0};
  std::vector<Vec2> local;
  for (int k = 0; k < n; ++k) {
    const double scale = k % 10 == 0 ? 1e4 : 50;
    x[k] = rng.uniform(-scale, scale), y[k] = rng.uniform(-scale, scale), phi[k] = rng.uniform(-40, 40);
    const int m = rng.integer(3, 14);
    // Round a point off the polygon's origin, so that its centre, where a lane past its last
    // vertex lands, often lies outside its box (a box that took such a lane would differ).
    const double ox = rng.uniform(-2, 2), oy = rng.uniform(-2, 2);
    for (int v = 0; v < m; ++v) {
      const double a = 2 * M_PI * v / m;
      local.push_back(Vec2(ox + rng.uniform(0.3, 1) * std::cos(a), oy + rng.uniform(0.3, 1) * std::sin(a)));
    }
    if (k % 97 == 5) local[local.size() - 1 - k % 3].x() = NAN;  // the box leaves it out
    begin.push_back(static_cast<int>(local.size()));
  }
  struct Out {
    std::vector<Vec2> world;
    std::vector<double> c, s, x0, x1, y0, y1;
  };
  auto run = [&](bool lanes) {
    Out o;
    o.world.assign(local.size(), Vec2(-7, -7));
    for (auto* v : {&o.c, &o.s, &o.x0, &o.x1, &o.y0, &o.y1}) v->assign(n, -7);
    GeometryArrays g;
    g.x = x.data(), g.y = y.data(), g.phi = phi.data(), g.vertex_begin = begin.data(), g.local = local.data();
    g.world = o.world.data(), g.cos_phi = o.c.data(), g.sin_phi = o.s.data();
    g.box_min_x = o.x0.data(), g.box_max_x = o.x1.data(), g.box_min_y = o.y0.data(), g.box_max_y = o.y1.data();
    if (lanes)
      EXPECT_TRUE(geometry_lanes(g, 3, n - 2));
    else
      geometry_scalar(g, 3, n - 2);
    return o;
  };
  const Out a = run(true), b = run(false);
  int differ = 0, untouched = 0;
  for (size_t v = 0; v < local.size(); ++v) {
    differ += !same_bits(a.world[v].x(), b.world[v].x()) || !same_bits(a.world[v].y(), b.world[v].y());
    untouched += a.world[v].x() == -7 && a.world[v].y() == -7;
  }
  int box_differ = 0;
  for (int k = 0; k < n; ++k) {
    differ += !same_bits(a.c[k], b.c[k]) || !same_bits(a.s[k], b.s[k]);
    // The same number (the sign of a zero aside): == on the values, and neither is NaN.
    box_differ += !(a.x0[k] == b.x0[k] && a.x1[k] == b.x1[k] && a.y0[k] == b.y0[k] && a.y1[k] == b.y1[k]);
  }
  EXPECT_EQ(differ, 0);
  EXPECT_EQ(box_differ, 0);
  // The vertices of polygons 0-2 and n-2, n-1 only, untouched by both.
  const int outside = begin[3] + (begin[n] - begin[n - 2]);
  EXPECT_EQ(untouched, outside);
  EXPECT_EQ(a.c[2], -7.0);
  EXPECT_EQ(a.c[n - 2], -7.0);
  EXPECT_NE(a.c[3], -7.0);
}

// A convex CCW polygon of n vertices around `centre` (radius about `size`, turned at random).
std::vector<Vec2> random_polygon(TestRandom& rng, const Vec2& centre, double size, int n) {
  std::vector<Vec2> p;
  const double turn = rng.uniform(0, 2 * M_PI), rx = size * rng.uniform(0.5, 1), ry = size * rng.uniform(0.5, 1);
  for (int v = 0; v < n; ++v) {
    const double a = 2 * M_PI * (v + rng.uniform(-0.3, 0.3)) / n;
    p.push_back(centre + rotate(Vec2(rx * std::cos(a), ry * std::sin(a)), std::cos(turn), std::sin(turn)));
  }
  return p;
}

Vec2 centroid_of(const std::vector<Vec2>& p) {
  Vec2 c = Vec2::Zero();
  for (const Vec2& v : p) c += v;
  return c / static_cast<double>(p.size());
}

// separated_lanes against separated_scalar on 10^4 random pairs of 3 to 8 vertices: apart, near,
// overlapping, touching along a common side (B the mirror image of A across one of A's edges,
// moved off by about the touching depth either way), touching at a corner (one vertex of A
// just past B's side or just short of it), with a NaN, and far from the origin; both
// the answer and B's facing edge must agree. Polygons of more than 8 vertices go to the scalar
// code (-1).
TEST(SeparationLanes, MatchesTheScalarEarlyOut) {
  if (!lanes_available()) GTEST_SKIP() << "this CPU has no AVX-512: the lanes do no pair";
  TestRandom rng(13);
  int differ = 0, separated = 0, not_separated = 0, near_depth = 0;
  for (int k = 0; k < 10000; ++k) {
    const int kind = k % 6;
    const Vec2 centre = kind == 4 ? Vec2(rng.uniform(-1e4, 1e4), rng.uniform(-1e4, 1e4)) : Vec2::Zero();
    const std::vector<Vec2> a = random_polygon(rng, centre, 1.0, rng.integer(3, 8));
    std::vector<Vec2> b;
    double depth = 1e-12;
    if (kind == 3) {
      // The mirror image across edge e of A (reversed: counter-clockwise again), moved off.
      const int e = rng.integer(0, static_cast<int>(a.size()) - 1);
      const Vec2 p0 = a[e], u = (a[(e + 1) % a.size()] - p0).normalized(), normal(u.y(), -u.x());
      const double off = rng.uniform(-3, 3) * depth;
      for (auto it = a.rbegin(); it != a.rend(); ++it) {
        const Vec2 r = *it - p0;
        b.push_back(p0 + r.dot(u) * u - r.dot(normal) * normal + off * normal);
      }
      ++near_depth;
    } else if (kind == 5) {
      // A square B with a side across A's furthest vertex along a random direction n, which pokes
      // past it by about the touching depth or stops short of it: that vertex decides alone.
      const double t = rng.uniform(0, 2 * M_PI);
      const Vec2 n(std::cos(t), std::sin(t)), u(-n.y(), n.x());
      double reach = -INFINITY;
      for (const Vec2& v : a) reach = std::max(reach, v.dot(n));
      const double h =
          reach + rng.uniform(-3, 3) * depth * 4;  // the side's distance along n (1/4 of the edge's length)
      const Vec2 base = h * n + u * rng.uniform(-0.5, 0.5);
      b = {base - 2 * u, base + 2 * u, base + 2 * u + 4 * n, base - 2 * u + 4 * n};  // counter-clockwise
      ++near_depth;
    } else {
      b = random_polygon(rng, centre + Vec2(rng.uniform(-2.5, 2.5), rng.uniform(-2.5, 2.5)), 1.0, rng.integer(3, 8));
      depth = rng.uniform(0, 0.05);
    }
    if (k % 200 == 7) b[rng.integer(0, static_cast<int>(b.size()) - 1)].y() = NAN;
    const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size());
    const Vec2 ca = centroid_of(a), cb = centroid_of(b);
    int facing_lanes = -5, facing_scalar = -6;
    const int lanes = separated_lanes(a.data(), na, ca, b.data(), nb, cb, depth, &facing_lanes);
    const int scalar = separated_scalar(a.data(), na, ca, b.data(), nb, cb, depth, &facing_scalar);
    differ += lanes != scalar || facing_lanes != facing_scalar;
    separated += scalar == 1;
    not_separated += scalar == 0;
  }
  EXPECT_EQ(differ, 0);
  // Both answers occur (measured: 7836 separated, 2164 not; with the lanes' last vertex left out
  // of the outside test, 7 pairs differ; with NaN not left out of the facing edge's maximum, 4).
  EXPECT_GT(separated, 5000);
  EXPECT_GT(not_separated, 1500);
  EXPECT_EQ(near_depth, 3333);
  // More than 8 vertices: not in lanes.
  const std::vector<Vec2> big = random_polygon(rng, Vec2::Zero(), 1.0, 9),
                          small = random_polygon(rng, Vec2(3, 0), 1, 4);
  int facing = -5;
  EXPECT_EQ(separated_lanes(big.data(), 9, centroid_of(big), small.data(), 4, centroid_of(small), 1e-12, &facing), -1);
  EXPECT_EQ(facing, -5);
}

}  // namespace
}  // namespace fragsim
