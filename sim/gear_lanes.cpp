// SPDX-License-Identifier: GPL-3.0-or-later
// gear_predict and gear_correct for eight polygons at once (gear_lanes.h).
//
// Compiled once for each target Highway supports (foreach_target.h) and chosen at run time; only
// the AVX-512 targets have a kernel. Each lane does gear.h's operations for its element in the
// order C++ evaluates them there (a + b + c is (a + b) + c). Floating-point contraction is off
// for this file (CMakeLists.txt): the AVX-512 target has fused multiply-add.
#include "sim/gear_lanes.h"

#undef HWY_TARGET_INCLUDE
#define HWY_TARGET_INCLUDE "sim/gear_lanes.cpp"
#include <hwy/foreach_target.h>  // IWYU pragma: keep
#include <hwy/highway.h>

HWY_BEFORE_NAMESPACE();
namespace fragsim {
namespace HWY_NAMESPACE {
namespace hn = hwy::HWY_NAMESPACE;

#if HWY_ARCH_X86 && HWY_TARGET <= HWY_AVX3

using D = hn::FixedTag<double, kLanes>;
using V = hn::Vec<D>;

bool Predict(GearArrays& r, size_t begin, size_t end) {
  const D d;
  double* const r0 = r[0].data();
  double* const r1 = r[1].data();
  double* const r2 = r[2].data();
  double* const r3 = r[3].data();
  double* const r4 = r[4].data();
  const double* const r5 = r[5].data();
  const V two = hn::Set(d, 2.0), three = hn::Set(d, 3.0), four = hn::Set(d, 4.0), five = hn::Set(d, 5.0);
  const V six = hn::Set(d, 6.0), ten = hn::Set(d, 10.0);
  size_t k = begin;
  for (; k + kLanes <= end; k += kLanes) {
    const V a1 = hn::LoadU(d, r1 + k), a2 = hn::LoadU(d, r2 + k), a3 = hn::LoadU(d, r3 + k);
    const V a4 = hn::LoadU(d, r4 + k), a5 = hn::LoadU(d, r5 + k);
    // r0 += r1 + r2 + r3 + r4 + r5
    hn::StoreU(hn::Add(hn::LoadU(d, r0 + k), hn::Add(hn::Add(hn::Add(hn::Add(a1, a2), a3), a4), a5)), d, r0 + k);
    // r1 += 2 r2 + 3 r3 + 4 r4 + 5 r5
    const V s1 = hn::Add(hn::Add(hn::Add(hn::Mul(two, a2), hn::Mul(three, a3)), hn::Mul(four, a4)), hn::Mul(five, a5));
    hn::StoreU(hn::Add(a1, s1), d, r1 + k);
    // r2 += 3 r3 + 6 r4 + 10 r5
    hn::StoreU(hn::Add(a2, hn::Add(hn::Add(hn::Mul(three, a3), hn::Mul(six, a4)), hn::Mul(ten, a5))), d, r2 + k);
    // r3 += 4 r4 + 10 r5
    hn::StoreU(hn::Add(a3, hn::Add(hn::Mul(four, a4), hn::Mul(ten, a5))), d, r3 + k);
    // r4 += 5 r5
    hn::StoreU(hn::Add(a4, hn::Mul(five, a5)), d, r4 + k);
  }
  gear_predict(r, k, end);
  return true;
}

bool Correct(GearArrays& r, const double* force, const double* mass, double half_dt2, double c0, size_t begin,
             size_t end) {
  const D d;
  double* const r0 = r[0].data();
  double* const r1 = r[1].data();
  double* const r2 = r[2].data();
  double* const r3 = r[3].data();
  double* const r4 = r[4].data();
  double* const r5 = r[5].data();
  const V h = hn::Set(d, half_dt2), c_0 = hn::Set(d, c0), c_1 = hn::Set(d, kGearCorrector[1]);
  const V c_3 = hn::Set(d, kGearCorrector[3]), c_4 = hn::Set(d, kGearCorrector[4]);
  const V c_5 = hn::Set(d, kGearCorrector[5]);
  size_t k = begin;
  for (; k + kLanes <= end; k += kLanes) {
    const V a2 = hn::LoadU(d, r2 + k);
    // delta = half_dt2 force / mass - r2
    const V delta = hn::Sub(hn::Div(hn::Mul(h, hn::LoadU(d, force + k)), hn::LoadU(d, mass + k)), a2);
    hn::StoreU(hn::Add(hn::LoadU(d, r0 + k), hn::Mul(c_0, delta)), d, r0 + k);
    hn::StoreU(hn::Add(hn::LoadU(d, r1 + k), hn::Mul(c_1, delta)), d, r1 + k);
    hn::StoreU(hn::Add(a2, delta), d, r2 + k);
    hn::StoreU(hn::Add(hn::LoadU(d, r3 + k), hn::Mul(c_3, delta)), d, r3 + k);
    hn::StoreU(hn::Add(hn::LoadU(d, r4 + k), hn::Mul(c_4, delta)), d, r4 + k);
    hn::StoreU(hn::Add(hn::LoadU(d, r5 + k), hn::Mul(c_5, delta)), d, r5 + k);
  }
  gear_correct(r, force, mass, half_dt2, c0, k, end);
  return true;
}

#else  // no kernel for this target

bool Predict(GearArrays&, size_t, size_t) { return false; }
bool Correct(GearArrays&, const double*, const double*, double, double, size_t, size_t) { return false; }

#endif

}  // namespace HWY_NAMESPACE
}  // namespace fragsim
HWY_AFTER_NAMESPACE();

#if HWY_ONCE
namespace fragsim {
HWY_EXPORT(Predict);
HWY_EXPORT(Correct);

bool gear_predict_lanes(GearArrays& r, size_t begin, size_t end) {
  return lanes_enabled() && HWY_DYNAMIC_DISPATCH(Predict)(r, begin, end);
}
bool gear_correct_lanes(GearArrays& r, const double* force, const double* mass, double half_dt2, double c0,
                        size_t begin, size_t end) {
  return lanes_enabled() && HWY_DYNAMIC_DISPATCH(Correct)(r, force, mass, half_dt2, c0, begin, end);
}
}  // namespace fragsim
#endif
