// SPDX-License-Identifier: GPL-3.0-or-later
// The switch of the vector-lane kernels (clip_lanes.h: the pressed bonded neighbours' overlaps;
// beam_lanes.h: the beams), eight items at once, one in each lane of an AVX-512 vector, chosen at
// run time through Highway's dynamic dispatch. Each gives the scalar code's results bit for bit.
#pragma once

namespace fragsim {

inline constexpr int kLanes = 8;  // doubles in an AVX-512 vector

// Whether this CPU runs the lane kernels (AVX-512), and whether they are switched on (the
// default). The switch is process-wide, for tests and the benchmark that compare the two paths.
bool lanes_available();
bool lanes_enabled();
void set_lanes_enabled(bool on);

}  // namespace fragsim
