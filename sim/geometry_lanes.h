// SPDX-License-Identifier: GPL-3.0-or-later
// The force pass's geometry (World::geometry_range: each polygon's cos and sin of phi, its
// world-frame vertices and bounding box) with a polygon's vertices in the lanes of a vector
// (AVX-512, chosen at run time through Highway's dynamic dispatch; lanes.h). The vertices are the
// scalar code's bit for bit; the box is the least and greatest of the same numbers (NaN left out,
// as std::min and std::max leave it out there), so the same but for the sign of a zero, which
// no comparison sees (test GeometryLanes.MatchesTheScalarGeometry).
#pragma once

#include <cstdint>

#include "sim/lanes.h"
#include "sim/vec2.h"

namespace fragsim {

struct GeometryArrays {
  const double *x = nullptr, *y = nullptr, *phi = nullptr;  // per polygon, predicted
  const int* vertex_begin = nullptr;
  const Vec2* local = nullptr;  // per vertex, the polygon's frame
  Vec2* world = nullptr;        // per vertex, written
  double *cos_phi = nullptr, *sin_phi = nullptr;
  double *box_min_x = nullptr, *box_max_x = nullptr, *box_min_y = nullptr, *box_max_y = nullptr;
};

// Polygons [begin, end): each one's cos and sin of phi, its vertices (centre + rotate(local, c,
// s), as World::world_vertices) and their bounding box, in one pass. geometry_lanes returns
// false, doing nothing, when lanes are off or unavailable.
void geometry_scalar(const GeometryArrays& g, int64_t begin, int64_t end);
bool geometry_lanes(const GeometryArrays& g, int64_t begin, int64_t end);

}  // namespace fragsim
