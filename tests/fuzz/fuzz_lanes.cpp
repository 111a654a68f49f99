// SPDX-License-Identifier: GPL-3.0-or-later
// libFuzzer target: the beam, Gear and geometry vector lanes (beam_lanes.h, gear_lanes.h,
// geometry_lanes.h) against the scalar code they stand for, bit for bit. The input gives one to
// three batches of eight beams from an offset of 0 to 7 in a longer list (now and then between
// any two polygons), up to 40 polygons' Gear derivatives, forces and masses, and a few polygons'
// vertices, angles and centres. Each value is a raw 64-bit pattern (any double: NaN, infinities,
// subnormals, -0) or a number of either sign in [1e-12, 1e13), so that the fuzzer reaches both
// the inputs of a running solid and the extremes. Checked:
// - beams: a lane the kernel takes gives evaluate_beam, breaking_ratio and counted_ratio's
//   values; it takes an intact beam exactly when the scalar code would go the fast way and the
//   counted breaking ratio is below 1 (the condition BeamLanes.MatchesTheScalarBeamBitForBit
//   tests), and every broken beam, whose force it zeroes and whose other outputs it leaves; the
//   beams outside its batches stay untouched;
// - Gear: the predictor, then the corrector, each from the same state over a range that the
//   input sets, give gear.h's values and leave the elements outside the range as they were;
// - geometry: the world-frame vertices and cos and sin of phi are geometry_scalar's, the boxes
//   the same numbers (a zero's sign may differ, as geometry_lanes.h says), and nothing of the
//   polygons outside the range is written.
// Two NaNs count as equal (which NaN an operation returns, when both operands are NaN, depends on
// the operand order the compiler chose); everything else must match bit for bit. Where the CPU
// has no AVX-512 the lanes take nothing and only that is checked (the log says which).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "sim/beam.h"
#include "sim/beam_lanes.h"
#include "sim/gear.h"
#include "sim/gear_lanes.h"
#include "sim/geometry_lanes.h"
#include "sim/model.h"

namespace {

using fragsim::kLanes;
using fragsim::Vec2;

struct Bytes {
  const uint8_t* data;
  size_t size, at = 0;
  uint64_t next(int bytes) {
    uint64_t v = 0;
    for (int k = 0; k < bytes; ++k) v = (v << 8) | (at < size ? data[at++] : 0);
    return v;
  }
  double unit() { return static_cast<double>(next(4)) / 4294967296.0; }  // [0, 1)
  // One byte picks the kind: 1 in 16 a raw bit pattern, else sign * [1, 10) * 10^[-12, 12].
  double value() {
    const uint64_t kind = next(1);
    if (kind % 16 == 0) {
      const uint64_t bits = next(8);
      double v;
      std::memcpy(&v, &bits, sizeof v);
      return v;
    }
    const double magnitude = (1 + 9 * unit()) * std::pow(10.0, static_cast<double>(next(1) % 25) - 12);
    return kind & 1 ? -magnitude : magnitude;
  }
  // A value near `centre` (a running solid's): centre + spread * [-1, 1), or now and then value().
  double near(double centre, double spread) { return next(1) % 8 == 0 ? value() : centre + spread * (2 * unit() - 1); }
  // An angle (rad): small as in a solid, or anywhere in a few turns (where wrap_angle and the
  // arctangent leave their fast paths: a branch-free kernel gives the fuzzer no coverage there,
  // so the input must reach them by itself), or value().
  double angle() {
    const uint64_t kind = next(1) % 4;
    return kind == 0 ? 16 * unit() - 8 : kind == 1 ? value() : near(0, 0.08);
  }
};

void check(bool ok, const char* what, long index) {
  if (!ok) {
    std::fprintf(stderr, "lanes differ from the scalar code: %s (element %ld)\n", what, index);
    std::abort();
  }
}

bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)); }

void beams(Bytes& in) {
  // Beams [begin, begin + 8 batches) of m go to the kernel; the others must stay untouched.
  const int batches = 1 + static_cast<int>(in.next(1) % 3), begin = static_cast<int>(in.next(1) % 8);
  const int m = begin + kLanes * batches + 3, n = 2 * m;
  std::vector<double> x(n), y(n), phi(n), cos_phi(n), sin_phi(n);
  std::vector<int> beam_i(m), beam_j(m);
  std::vector<fragsim::BeamConstants> constants(m);
  std::vector<double> length(m);
  std::vector<Vec2> direction0(m);
  std::vector<uint8_t> intact(m);
  for (int b = 0; b < m; ++b) {
    // l0 and psi0, then the beam stretched, turned and its ends turned, about as in a solid, or not.
    const double l0 = in.near(1, 0.5), psi0 = in.near(0, 4), strain = in.near(0, 0.05), turn = in.angle();
    const double cx = in.near(0, 100), cy = in.near(0, 100);
    const double l = l0 * (1 + strain), psi = psi0 + turn;
    x[2 * b] = cx, y[2 * b] = cy, x[2 * b + 1] = cx + l * std::cos(psi), y[2 * b + 1] = cy + l * std::sin(psi);
    phi[2 * b] = in.angle(), phi[2 * b + 1] = in.angle();
    beam_i[b] = 2 * b, beam_j[b] = 2 * b + 1;
    if (in.next(1) % 4 == 0) {  // now and then between any two polygons (shared, either order, or one)
      beam_i[b] = static_cast<int>(in.next(2) % n);
      beam_j[b] = static_cast<int>(in.next(2) % n);
    }
    constants[b] = {in.near(5e9, 4e9), in.near(5e9, 4e9), in.near(5e9, 4e9), in.near(1e-10, 9e-11)};
    length[b] = l0;
    direction0[b] = Vec2(std::cos(psi0), std::sin(psi0));
    const uint64_t flag = in.next(1);
    intact[b] = static_cast<uint8_t>(flag % 8 == 0 ? 0 : flag);  // any non-zero byte is intact
  }
  for (int k = 0; k < n; ++k) cos_phi[k] = std::cos(phi[k]), sin_phi[k] = std::sin(phi[k]);
  const double t_eps = in.near(0.03, 0.029), t_theta = in.near(0.07, 0.06);
  const bool stretch_mode = in.next(1) % 2 == 0;
  const fragsim::BreakMode mode = stretch_mode ? fragsim::BreakMode::kStretch : fragsim::BreakMode::kAll;
  constexpr double kSentinel = -123.0;
  std::vector<double> strain(m, kSentinel), theta_i(m, kSentinel), theta_j(m, kSentinel), ratio(m, kSentinel),
      energy(m, kSentinel), force(4 * m, kSentinel);
  fragsim::BeamArrays a;
  a.x = x.data(), a.y = y.data(), a.phi = phi.data(), a.cos_phi = cos_phi.data(), a.sin_phi = sin_phi.data();
  a.beam_i = beam_i.data(), a.beam_j = beam_j.data(), a.constants = constants.data(), a.length = length.data();
  a.direction0 = direction0.data(), a.intact = intact.data();
  a.t_eps = t_eps, a.t_theta = t_theta, a.stretch_mode = stretch_mode;
  a.strain = strain.data(), a.theta_i = theta_i.data(), a.theta_j = theta_j.data(), a.ratio = ratio.data();
  a.energy = energy.data(), a.force = force.data();
  std::vector<uint8_t> done(batches, 0);
  const int64_t evaluated = fragsim::evaluate_beams_lanes(a, begin, batches, done.data());
  auto untouched = [&](int b) {
    return strain[b] == kSentinel && theta_i[b] == kSentinel && theta_j[b] == kSentinel && ratio[b] == kSentinel &&
           energy[b] == kSentinel;
  };
  for (int b = 0; b < m; ++b) {
    if (b >= begin && b < begin + kLanes * batches && fragsim::lanes_available()) continue;
    check(untouched(b) && force[4 * b] == kSentinel && force[4 * b + 1] == kSentinel && force[4 * b + 2] == kSentinel &&
              force[4 * b + 3] == kSentinel,
          "a beam outside the batches written", b);
  }
  if (!fragsim::lanes_available()) {
    check(evaluated == -1, "the lanes took beams without AVX-512", -1);
    return;
  }
  int taken_intact = 0;
  for (int b = begin; b < begin + kLanes * batches; ++b) {
    const bool lane = done[(b - begin) / kLanes] >> ((b - begin) % kLanes) & 1;
    if (!intact[b]) {
      check(lane, "a broken beam not done", b);
      for (int c = 0; c < 4; ++c) check(same(force[4 * b + c], 0.0), "a broken beam's force is not +0", b);
      check(untouched(b), "a broken beam's outputs written", b);
      continue;
    }
    const int i = beam_i[b], j = beam_j[b];
    const Vec2 d(x[j] - x[i], y[j] - y[i]);
    const fragsim::BeamEvaluation e =
        fragsim::evaluate_beam(constants[b], length[b], direction0[b], d, phi[i], phi[j], cos_phi[i], sin_phi[i]);
    const double r =
        fragsim::counted_ratio(fragsim::breaking_ratio(e.strain, e.theta_i, e.theta_j, t_eps, t_theta), e.strain, mode);
    // The scalar code's fast way: small_angle_atan2's series, wrap_angle's fast path; and no break.
    const Vec2 u_i = fragsim::rotate(direction0[b], cos_phi[i], sin_phi[i]);
    const double ay = fragsim::cross(u_i, d), ax = u_i.dot(d);
    const double turned = phi[j] - phi[i] + e.theta_i;
    const bool fast = ax > 0 && std::abs(ay) <= 0.125 * ax && turned >= -M_PI && turned <= M_PI && r < 1;
    check(lane == fast, lane ? "the lanes took a beam the scalar code would not take fast" : "a fast beam not taken",
          b);
    if (!lane) {
      check(untouched(b), "a beam not taken has outputs written", b);
      continue;
    }
    ++taken_intact;
    check(same(strain[b], e.strain), "strain", b);
    check(same(theta_i[b], e.theta_i), "theta_i", b);
    check(same(theta_j[b], e.theta_j), "theta_j", b);
    check(same(ratio[b], r), "counted ratio", b);
    check(same(energy[b], e.energy), "energy", b);
    check(same(force[4 * b], e.force_j.x()) && same(force[4 * b + 1], e.force_j.y()), "force", b);
    check(same(force[4 * b + 2], e.torque_j) && same(force[4 * b + 3], e.torque_i), "torques", b);
  }
  check(evaluated == taken_intact, "the count of intact beams evaluated", evaluated);
}

void gear(Bytes& in) {
  const size_t n = in.next(1) % 41;
  const size_t begin = n == 0 ? 0 : in.next(1) % (n + 1), end = begin + (n == begin ? 0 : in.next(1) % (n - begin + 1));
  fragsim::GearArrays r;
  for (auto& a : r) {
    a.resize(n);
    for (double& v : a) v = in.value();
  }
  std::vector<double> force(n), mass(n);
  for (size_t k = 0; k < n; ++k) force[k] = in.value(), mass[k] = in.value();
  const double half_dt2 = in.value();
  const double c0 = in.next(1) % 2 ? fragsim::kGearCorrector[0] : fragsim::kGearCorrectorVelocityDependent0;
  fragsim::GearArrays lanes = r, scalar = r;
  // Each against the scalar code from the same state: the predictor first (the corrector after
  // it could round a predictor's difference away), then the corrector.
  auto compare = [&](const char* what) {
    for (int k = 0; k < 6; ++k)
      for (size_t e = 0; e < n; ++e) {
        check(same(lanes[k][e], scalar[k][e]), what, static_cast<long>(6 * e + k));
        if (e < begin || e >= end)
          check(std::memcmp(&lanes[k][e], &r[k][e], sizeof(double)) == 0, "Gear: an element outside the range changed",
                static_cast<long>(6 * e + k));
      }
  };
  const bool predicted = fragsim::gear_predict_lanes(lanes, begin, end);
  check(predicted == fragsim::lanes_available(), "Gear predictor lanes ran without AVX-512", -1);
  if (!predicted) {
    compare("Gear predictor lanes wrote without AVX-512");
    return;
  }
  fragsim::gear_predict(scalar, begin, end);
  compare("Gear predictor");
  check(fragsim::gear_correct_lanes(lanes, force.data(), mass.data(), half_dt2, c0, begin, end),
        "Gear corrector lanes did not run", -1);
  fragsim::gear_correct(scalar, force.data(), mass.data(), half_dt2, c0, begin, end);
  compare("Gear corrector");
}

void geometry(Bytes& in) {
  const int n = 1 + static_cast<int>(in.next(1) % 6);
  std::vector<double> x(n), y(n), phi(n);
  std::vector<int> vertex_begin{0};
  std::vector<Vec2> local;
  for (int k = 0; k < n; ++k) {
    x[k] = in.near(0, 100), y[k] = in.near(0, 100), phi[k] = in.angle();
    const int m = 3 + static_cast<int>(in.next(1) % 18);  // 3 to 20 vertices: up to three vectors
    // Round a point off the polygon's origin, so that its centre (where the lanes past the
    // polygon's last vertex land) often lies outside its box.
    const double ox = in.near(0, 2), oy = in.near(0, 2);
    for (int v = 0; v < m; ++v) {
      const double angle = 2 * M_PI * v / m, radius = in.near(0.6, 0.4);
      local.push_back(Vec2(ox + radius * std::cos(angle), oy + radius * std::sin(angle)));
    }
    vertex_begin.push_back(static_cast<int>(local.size()));
  }
  const int begin = static_cast<int>(in.next(1) % (n + 1));
  const int end = begin + static_cast<int>(in.next(1) % (n - begin + 1));
  struct Out {
    std::vector<Vec2> world;
    std::vector<double> c, s, x0, x1, y0, y1;
  };
  auto run = [&](bool lanes, bool* ran) {
    Out o;
    o.world.assign(local.size(), Vec2(-7, -7));
    for (auto* v : {&o.c, &o.s, &o.x0, &o.x1, &o.y0, &o.y1}) v->assign(n, -7);
    fragsim::GeometryArrays g;
    g.x = x.data(), g.y = y.data(), g.phi = phi.data(), g.vertex_begin = vertex_begin.data(), g.local = local.data();
    g.world = o.world.data(), g.cos_phi = o.c.data(), g.sin_phi = o.s.data();
    g.box_min_x = o.x0.data(), g.box_max_x = o.x1.data(), g.box_min_y = o.y0.data(), g.box_max_y = o.y1.data();
    if (lanes)
      *ran = fragsim::geometry_lanes(g, begin, end);
    else
      fragsim::geometry_scalar(g, begin, end);
    return o;
  };
  bool ran = false;
  const Out a = run(true, &ran), b = run(false, nullptr);
  check(ran == fragsim::lanes_available(), "geometry lanes ran without AVX-512", -1);
  if (!ran) return;
  for (size_t v = 0; v < local.size(); ++v)
    check(same(a.world[v].x(), b.world[v].x()) && same(a.world[v].y(), b.world[v].y()), "world-frame vertex",
          static_cast<long>(v));
  for (int k = 0; k < n; ++k) {
    check(same(a.c[k], b.c[k]) && same(a.s[k], b.s[k]), "cos and sin of phi", k);
    // The box as numbers: the least and greatest of the same values, but a zero's sign may differ
    // (geometry_lanes.h; the box is only compared). The fuzzer found such a polygon at the origin.
    check(a.x0[k] == b.x0[k] && a.x1[k] == b.x1[k] && a.y0[k] == b.y0[k] && a.y1[k] == b.y1[k], "box", k);
  }
}

}  // namespace

// Says in the log whether the lanes are compared at all (without AVX-512 only their refusal is).
extern "C" int LLVMFuzzerInitialize(int*, char***) {
  std::fprintf(stderr, "fuzz_lanes: %s\n",
               fragsim::lanes_available() ? "AVX-512: the lanes against the scalar code"
                                          : "no AVX-512: the lanes take nothing, which is all that is checked");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  Bytes in{data, size};
  beams(in);
  gear(in);
  geometry(in);
  return 0;
}
