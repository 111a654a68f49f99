// SPDX-License-Identifier: GPL-3.0-or-later
// Overlap repulsion between two rigid convex polygons (docs/model.md#contacts, paper eq. 2):
// F = Y A / L_c with 1/L_c = (1/r_i + 1/r_j)/2, perpendicular to the contact line P1P2, at its
// midpoint. More than two crossings: normal perpendicular to the sum of the chords, at the
// overlap's centroid. No crossing (containment): along the centre line, at the overlap's centroid.
#pragma once

#include "sim/clip.h"
#include "sim/vec2.h"

namespace fragsim {

enum class ContactKind { kNone, kTwoCrossings, kManyCrossings, kContained };

// kPaper: the paper's force law above (docs/model.md#contacts). It is not the gradient of any
// potential: its magnitude follows A but the area's gradient follows the contact line's length,
// so a vibrating solid gains energy from its contacts (docs/model.md#contact-law).
// kPotential: the exact negative gradient of V = Y A^2 / (2 L_c h) with respect to both
// polygons' positions and angles, h a length fixed for the pair: the length S of their shared
// Voronoi side when they are neighbours, but at least kHexagonSide * L_c, the side of the
// regular hexagon of equal-area diameter L_c (and that when they are not neighbours). Its
// magnitude is Y A |P1P2| / (L_c h): for neighbours pressed face to face (|P1P2| = S, to first
// order in the depth) with S >= the hexagon side exactly the paper's Y A / L_c; S/h of it for
// shorter sides; |P1P2|/h of it for a contact line longer than h. Energy is conserved.
// Containment (no crossing: the area does not change with small motions) keeps the paper's
// force, so the force jumps there from ~0 to Y A / L_c and no energy is counted for it.
enum class ContactLaw { kPaper, kPotential };

// Side of the regular hexagon of equal-area diameter 1: sqrt(pi / (6 sqrt 3)).
inline constexpr double kHexagonSide = 0.5498180553956339;

struct Contact {
  ContactKind kind = ContactKind::kNone;
  double area = 0;             // cm^2, overlap area A
  Vec2 normal = Vec2::Zero();  // unit, from i towards j: the force on j is +force * normal
  Vec2 point = Vec2::Zero();   // cm, where the force acts
  double force = 0;            // dyn, Y A / L_c (before damping)
  double energy = 0;           // erg, V = Y A^2 / (2 L_c h) (potential law; 0 for the paper's,
                               // which has no potential)
  double stiffness = 0;        // dyn/cm, d force / d depth: Y |P1P2| / L_c (paper law),
                               // Y |P1P2|^2 / (L_c h) (potential law); for damping
};

// Relative area below which two polygons count as touching (numerical sliver of a shared side).
inline constexpr double kTouchingAreaFraction = 1e-10;
// Early outs treat a polygon lying outside an edge line of the other, up to this depth times
// sqrt(min_area), as touching: the overlap is then at most ~2.5e-12 min_area, below the above.
inline constexpr double kTouchingDepthFraction = 1e-12;

// compute_contact's early out for a pair without a known facing edge: *b_facing is the edge of
// b whose outward normal points most towards ca - cb (the first such); returns 1 when a lies
// outside that edge's line up to `depth` (cm), or b outside the line of a's edge facing cb - ca,
// else 0. (separation_lanes.h does the same in vector lanes.)
int separated_scalar(const Vec2* a, int na, const Vec2& ca, const Vec2* b, int nb, const Vec2& cb, double depth,
                     int* b_facing);

// a, b: world-frame CCW vertices; ca, cb: centroids; ra, rb: equal-area diameters (cm);
// min_area: the smaller polygon's area (cm^2); Y: dyn/cm^2.
// facing_edge: b's edge facing a, if known (bonded neighbours: their common side); then the
// separation early-out is skipped (the caller has tested it) and clipping starts at that edge.
// shared_side: the length of their shared Voronoi side (cm; 0 when they are not neighbours),
// which sets h of the potential law.
// facing_edge_reach: convex_overlap's first_edge_reach for facing_edge (NaN: computed there).
bool compute_contact(const Vec2* a, int na, const Vec2& ca, double ra, const Vec2* b, int nb, const Vec2& cb, double rb,
                     double min_area, double Y, Contact* out, int facing_edge = -1, ContactLaw law = ContactLaw::kPaper,
                     double shared_side = 0, double facing_edge_reach = NAN);

// The contact of an overlap that convex_overlap found (it returned true; with area_gradient for
// the potential law): compute_contact's second half, for callers that clip the pairs themselves
// (World's bonded neighbours, eight at a time: clip_lanes.h).
void contact_from_overlap(const ConvexOverlap& overlap, const Vec2& ca, double ra, const Vec2& cb, double rb, double Y,
                          Contact* out, ContactLaw law = ContactLaw::kPaper, double shared_side = 0);

}  // namespace fragsim
