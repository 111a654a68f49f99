// SPDX-License-Identifier: GPL-3.0-or-later
// The switch of the vector-lane kernels, chosen at run time through Highway's dynamic dispatch
// (AVX-512: 8 doubles a vector). Each gives the scalar code's results bit for bit:
// - clip_lanes.h: the pressed bonded neighbours' overlaps, eight pairs at once;
// - beam_lanes.h: the beams, eight at once;
// - gear_lanes.h: the Gear predictor and corrector, eight polygons at once;
// - geometry_lanes.h: a polygon's world-frame vertices and box, its vertices in the lanes;
// - separation_lanes.h: the other pairs' early out, each polygon's vertices in the lanes.
#pragma once

namespace fragsim {

inline constexpr int kLanes = 8;  // doubles in an AVX-512 vector

// Whether this CPU runs the lane kernels (AVX-512), and whether they are switched on (the
// default). The switch is process-wide, for tests and the benchmark that compare the two paths.
bool lanes_available();
bool lanes_enabled();
void set_lanes_enabled(bool on);

}  // namespace fragsim
