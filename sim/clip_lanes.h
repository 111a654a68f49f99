// SPDX-License-Identifier: GPL-3.0-or-later
// convex_overlap for eight pressed bonded neighbours at once, one pair in each lane of a vector
// (AVX-512, chosen at run time through Highway's dynamic dispatch). docs/performance.md#lanes.
//
// It takes the clipper's thin-overlap path (clip.cpp) with the same arithmetic in the same order,
// so each pair's ConvexOverlap is the scalar convex_overlap's bit for bit (test
// ClipLanes.MatchesTheScalarClipperBitForBit). Pairs it does not take (A of more than 8 or B of
// 3 vertices, overlaps that are not thin, a NaN reach or side value, more than two crossings, an
// overlap of more than 12 vertices, a CPU without AVX-512) are left to the caller, which clips
// them with convex_overlap.
#pragma once

#include <cstdint>

#include "sim/clip.h"
#include "sim/lanes.h"

namespace fragsim {

inline constexpr int kOverlapLanes = kLanes;

// The pairs of a batch: A = base[a_begin .. a_begin + na), B = base[b_begin .. b_begin + nb),
// B's first edge and its reach (edge_reach; it must be a number: the bonded neighbours keep it),
// and the touching tolerance, as convex_overlap takes them (area_gradient false). Lanes past
// `used` are ignored but must hold values of the right type (the struct is value-initialised).
// base must hold at least four vertices (lanes not taken read base[0..3]).
struct OverlapBatch {
  int64_t a_begin[kOverlapLanes] = {};
  int64_t na[kOverlapLanes] = {};
  int64_t b_begin[kOverlapLanes] = {};
  int64_t nb[kOverlapLanes] = {};
  int64_t first_edge[kOverlapLanes] = {};
  double first_edge_reach[kOverlapLanes] = {};
  double area_tolerance[kOverlapLanes] = {};
  int used = 0;
};

// Computes the pairs it takes: for each lane L in the returned mask, out[L] and overlaps[L] are
// what convex_overlap(A, na, B, nb, &out[L], area_tolerance, first_edge, false, reach) would give
// (out and its return value). Returns 0 without touching out when lanes are off or unavailable
// (lanes.h).
unsigned convex_overlap_lanes(const Vec2* base, const OverlapBatch& batch, ConvexOverlap* out, bool* overlaps);

}  // namespace fragsim
