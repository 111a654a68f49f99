// SPDX-License-Identifier: GPL-3.0-or-later
// gear_predict and gear_correct (gear.h) eight polygons at a time, one in each lane of a vector
// (AVX-512, chosen at run time through Highway's dynamic dispatch; lanes.h). The same operations
// in the same order for each element, so the same results bit for bit (test
// GearLanes.MatchTheScalarGearBitForBit); the elements past the last full vector are done by
// gear.h's loops.
#pragma once

#include <cstddef>

#include "sim/gear.h"
#include "sim/lanes.h"

namespace fragsim {

// As gear_predict(r, begin, end) and gear_correct(r, force, mass, half_dt2, c0, begin, end).
// Return false, doing nothing, when lanes are off or unavailable.
bool gear_predict_lanes(GearArrays& r, size_t begin, size_t end);
bool gear_correct_lanes(GearArrays& r, const double* force, const double* mass, double half_dt2, double c0,
                        size_t begin, size_t end);

}  // namespace fragsim
