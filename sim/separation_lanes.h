// SPDX-License-Identifier: GPL-3.0-or-later
// compute_contact's early out for pairs without a common side (sim/contact.cpp) with a polygon's
// vertices in the lanes of a vector (AVX-512, chosen at run time through Highway's dynamic
// dispatch; lanes.h): the edge of B facing A, whether A lies outside it, the edge of A facing B
// and whether B lies outside that. The scalar loops there exit on data (the facing edge's
// running maximum, the first vertex inside) and mispredict often; here each is one vector
// operation and a reduction, with the same arithmetic, so the answers are the same (test
// SeparationLanes.MatchesTheScalarEarlyOut).
#pragma once

#include "sim/lanes.h"
#include "sim/vec2.h"

namespace fragsim {

// For polygons A (na vertices, centroid ca) and B: *b_facing is the edge of B whose outward
// normal points most towards ca - cb (the first such edge); returns 1 when A lies outside that
// edge's line up to `depth`, or B outside the line of A's edge facing cb - ca; 0 otherwise.
// Returns -1, doing nothing, when lanes are off or unavailable or a polygon has more than
// kLanes vertices.
int separated_lanes(const Vec2* a, int na, const Vec2& ca, const Vec2* b, int nb, const Vec2& cb, double depth,
                    int* b_facing);

}  // namespace fragsim
