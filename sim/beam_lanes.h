// SPDX-License-Identifier: GPL-3.0-or-later
// The beams eight at a time, one beam in each lane of a vector (AVX-512, chosen at run time
// through Highway's dynamic dispatch; lanes.h). docs/performance.md#lanes.
//
// Each lane does evaluate_beam, breaking_ratio and counted_ratio (beam.h) with the same
// arithmetic in the same order, so what it stores is the scalar code's bit for bit (test
// BeamLanes.MatchesTheScalarBeamBitForBit). The beams it does not take are left to the caller:
// bending angles past the small-angle arctangent or the wrap's fast path, and any
// whose counted breaking ratio is not below 1 (it may break; NaN too).
#pragma once

#include <cstdint>

#include "sim/lanes.h"
#include "sim/model.h"
#include "sim/vec2.h"

namespace fragsim {

// What World::beam_block reads and writes, as arrays. Per polygon: the predicted x, y, phi and
// cos and sin of phi. Per beam: its polygons, constants, l0, initial direction and intact flag;
// and the outputs: strain, bending angles, counted breaking ratio, energy and the force, four
// doubles a beam (the force on j: x, y; the torque on j, then on i).
struct BeamArrays {
  const double *x = nullptr, *y = nullptr, *phi = nullptr, *cos_phi = nullptr, *sin_phi = nullptr;
  const int *beam_i = nullptr, *beam_j = nullptr;
  const BeamConstants* constants = nullptr;
  const double* length = nullptr;
  const Vec2* direction0 = nullptr;
  const uint8_t* intact = nullptr;
  double t_eps = 0, t_theta = 0;  // the breaking thresholds (t_theta in rad)
  bool stretch_mode = true;       // BreakMode::kStretch (a beam counts only while stretched)
  double *strain = nullptr, *theta_i = nullptr, *theta_j = nullptr, *ratio = nullptr, *energy = nullptr;
  double* force = nullptr;
};

// The beams [begin, begin + kLanes batches), kLanes at a time: done[n] is the mask of batch n's
// lanes (bit L: beam begin + kLanes n + L) it did as the scalar code would: the intact beams that
// do not break (their strain, angles, ratio, energy and force written) and the broken beams
// (their force zero, their other outputs untouched). The other beams' force slots are written
// with values to be overwritten; their other outputs are untouched. Each beam's outputs depend
// on its own inputs only, so the caller may evaluate the others afterwards. Returns how many
// intact beams it evaluated, or -1 (writing nothing) when lanes are off or unavailable.
int64_t evaluate_beams_lanes(const BeamArrays& a, int64_t begin, int64_t batches, uint8_t* done);

}  // namespace fragsim
