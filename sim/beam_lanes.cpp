// SPDX-License-Identifier: GPL-3.0-or-later
// evaluate_beam, breaking_ratio and counted_ratio (beam.h) for eight beams at once, one beam in
// each lane (beam_lanes.h).
//
// Compiled once for each target Highway supports (foreach_target.h) and chosen at run time; only
// the AVX-512 targets (8 doubles a vector) have a kernel, the others take no beam. Each lane runs
// beam.h's operations in the order that C++ evaluates them there (Eigen's 2-vectors included:
// norm is sqrt(x x + y y), dot x x' + y y', a scalar times a vector each component). Where beam.h
// branches on data, the lanes compute the fast path and leave the lanes that would not take it
// to the caller: small_angle_atan2's std::atan2 and wrap_angle's std::remainder.
// Floating-point contraction is off for this file and for world.cpp, which evaluates the scalar
// beams (CMakeLists.txt): the AVX-512 target has fused multiply-add.
// NaN: Highway's comparisons are ordered, as C++'s <, <=, >, >= are; a NaN position, angle, l0 or
// direction makes the arctangent's, the wrap's or the ratio's test false, so such a beam goes to
// the caller.
// Test: BeamLanes.MatchesTheScalarBeamBitForBit (tests/test_lanes.cpp).
#include "sim/beam_lanes.h"

#include <cmath>
#include <cstring>

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sim/beam_lanes.cpp"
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

static_assert(sizeof(BeamConstants) == 4 * sizeof(double), "BeamConstants: alpha, beta, delta, c");
static_assert(sizeof(Vec2) == 2 * sizeof(double), "Vec2: x, y");

// Beams [b, b + kLanes): returns the lanes done (the broken beams among them) and adds the intact
// beams it evaluated to *evaluated.
HWY_INLINE unsigned Batch(const BeamArrays& a, int64_t b, int64_t* evaluated) {
  const D d;
  auto k = [&](double value) HWY_ATTR { return hn::Set(d, value); };
  uint8_t intact_bits[8] = {};
  for (int lane = 0; lane < kLanes; ++lane) intact_bits[0] |= static_cast<uint8_t>((a.intact[b + lane] != 0) << lane);
  if (intact_bits[0] == 0) {  // all broken: zero forces (what the scalar code writes for a broken beam)
    for (int r = 0; r < 4; ++r) hn::StoreU(hn::Zero(d), d, a.force + 4 * b + r * kLanes);
    return 0xff;
  }
  const M intact = hn::LoadMaskBits(d, intact_bits);

  const int* i = a.beam_i + b;
  const int* j = a.beam_j + b;
  // Per-element loads, not gathers: a gather of eight doubles costs more than eight loads on the
  // machine measured (docs/performance.md#lanes; the explosion's beams 0.28 s with gathers,
  // 0.23 s so).
  auto gather = [&](const double* base, const int* index) HWY_ATTR {
    alignas(64) double t[kLanes];
    for (int lane = 0; lane < kLanes; ++lane) t[lane] = base[index[lane]];
    return hn::Load(d, t);
  };
  V alpha, beta, delta, c_flex;
  hn::LoadInterleaved4(d, &a.constants[b].alpha, alpha, beta, delta, c_flex);
  V u0x, u0y;
  hn::LoadInterleaved2(d, a.direction0[b].data(), u0x, u0y);
  const V l0 = hn::LoadU(d, a.length + b);
  const V phi_i = gather(a.phi, i), phi_j = gather(a.phi, j);
  const V cos_i = gather(a.cos_phi, i), sin_i = gather(a.sin_phi, i);
  const V dx = hn::Sub(gather(a.x, j), gather(a.x, i));
  const V dy = hn::Sub(gather(a.y, j), gather(a.y, i));

  // evaluate_beam.
  const V l = hn::Sqrt(hn::Add(hn::Mul(dx, dx), hn::Mul(dy, dy)));
  const V inverse_l = hn::Div(k(1.0), l);
  const V ex = hn::Mul(dx, inverse_l), ey = hn::Mul(dy, inverse_l);
  const V uix = hn::Sub(hn::Mul(cos_i, u0x), hn::Mul(sin_i, u0y));  // rotate(u0, cos_i, sin_i)
  const V uiy = hn::Add(hn::Mul(sin_i, u0x), hn::Mul(cos_i, u0y));
  const V cross_y = hn::Sub(hn::Mul(uix, dy), hn::Mul(uiy, dx));  // cross(u_i, d)
  const V dot_x = hn::Add(hn::Mul(uix, dx), hn::Mul(uiy, dy));    // u_i.dot(d)
  // small_angle_atan2(cross_y, dot_x), its series; the lanes outside its range go to the caller.
  const M small = hn::And(hn::Gt(dot_x, hn::Zero(d)), hn::Le(hn::Abs(cross_y), hn::Mul(k(0.125), dot_x)));
  const V t = hn::Div(cross_y, dot_x), z = hn::Mul(t, t), z2 = hn::Mul(z, z), z4 = hn::Mul(z2, z2);
  const V q0 =
      hn::Add(hn::Sub(k(1.0), hn::Mul(z, k(1.0 / 3))), hn::Mul(z2, hn::Sub(k(1.0 / 5), hn::Mul(z, k(1.0 / 7)))));
  const V q1 =
      hn::Add(hn::Sub(k(1.0 / 9), hn::Mul(z, k(1.0 / 11))), hn::Mul(z2, hn::Sub(k(1.0 / 13), hn::Mul(z, k(1.0 / 15)))));
  const V theta_i = hn::Neg(hn::Mul(t, hn::Add(q0, hn::Mul(z4, hn::Add(q1, hn::Mul(z4, k(1.0 / 17)))))));
  // wrap_angle's fast path (the others go to the caller).
  const V theta_j = hn::Add(hn::Sub(phi_j, phi_i), theta_i);
  const M wrapped = hn::And(hn::Ge(theta_j, k(-M_PI)), hn::Le(theta_j, k(M_PI)));
  const V stretch = hn::Sub(l, l0);
  const V strain = hn::Div(stretch, l0);  // (l - l0) / l0, the same subtraction
  const V sum = hn::Add(theta_i, theta_j), diff = hn::Sub(theta_j, theta_i);
  const V shear = hn::Mul(hn::Mul(hn::Mul(beta, k(0.25)), l0), l0);
  const V flex = hn::Div(hn::Mul(l0, l0), c_flex);
  const V energy = hn::Add(hn::Add(hn::Mul(hn::Mul(hn::Mul(k(0.5), alpha), stretch), stretch),
                                   hn::Mul(hn::Mul(hn::Mul(k(0.5), shear), sum), sum)),
                           hn::Mul(hn::Mul(hn::Mul(k(0.5), flex), diff), diff));
  // force_j = -alpha stretch e + (2 shear sum / l) perp(e), perp(e) = (-e_y, e_x).
  const V along = hn::Mul(hn::Neg(alpha), stretch);
  const V across = hn::Mul(hn::Mul(hn::Mul(k(2.0), shear), sum), inverse_l);
  const V fx = hn::Add(hn::Mul(along, ex), hn::Mul(across, hn::Neg(ey)));
  const V fy = hn::Add(hn::Mul(along, ey), hn::Mul(across, ex));
  const V bend = hn::Mul(hn::Neg(shear), sum), twist = hn::Mul(flex, diff);
  const V torque_i = hn::Add(bend, twist), torque_j = hn::Sub(bend, twist);

  // breaking_ratio: s^2 + max(|theta_i|, |theta_j|) / t_theta, std::max(a, b) = a < b ? b : a.
  const V s = hn::Div(strain, k(a.t_eps));
  const V abs_i = hn::Abs(theta_i), abs_j = hn::Abs(theta_j);
  const V ratio = hn::Add(hn::Mul(s, s), hn::Div(hn::IfThenElse(hn::Lt(abs_i, abs_j), abs_j, abs_i), k(a.t_theta)));
  // counted_ratio: ratio times 1 or 0.
  const V counted = a.stretch_mode ? hn::Mul(ratio, hn::IfThenElseZero(hn::Gt(strain, hn::Zero(d)), k(1.0))) : ratio;

  const M taken = hn::And(hn::And(intact, small), hn::And(wrapped, hn::Lt(counted, k(1.0))));
  hn::BlendedStore(strain, taken, d, a.strain + b);
  hn::BlendedStore(theta_i, taken, d, a.theta_i + b);
  hn::BlendedStore(theta_j, taken, d, a.theta_j + b);
  hn::BlendedStore(counted, taken, d, a.ratio + b);
  hn::BlendedStore(energy, taken, d, a.energy + b);
  // The force: zero for a broken beam (its other outputs untouched, as in the scalar code).
  hn::StoreInterleaved4(hn::IfThenElseZero(intact, fx), hn::IfThenElseZero(intact, fy),
                        hn::IfThenElseZero(intact, torque_j), hn::IfThenElseZero(intact, torque_i), d, a.force + 4 * b);
  uint8_t taken_bits[8] = {};
  hn::StoreMaskBits(d, taken, taken_bits);
  *evaluated += __builtin_popcount(taken_bits[0]);
  return taken_bits[0] | static_cast<uint8_t>(~intact_bits[0]);
}

// One loop over the batches, so that the out-of-order core overlaps one batch's long chain
// (square root, three divisions in a row) with the next.
int64_t BeamKernel(const BeamArrays& a, int64_t begin, int64_t batches, uint8_t* done) {
  int64_t evaluated = 0;
  for (int64_t n = 0; n < batches; ++n) done[n] = static_cast<uint8_t>(Batch(a, begin + n * kLanes, &evaluated));
  return evaluated;
}

#else  // no kernel for this target

int64_t BeamKernel(const BeamArrays&, int64_t, int64_t, uint8_t*) { return -1; }

#endif

}  // namespace HWY_NAMESPACE
}  // namespace fragsim
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fragsim {
HWY_EXPORT(BeamKernel);

int64_t evaluate_beams_lanes(const BeamArrays& a, int64_t begin, int64_t batches, uint8_t* done) {
  if (!lanes_enabled()) return -1;
  return HWY_DYNAMIC_DISPATCH(BeamKernel)(a, begin, batches, done);
}
}  // namespace fragsim
#endif
