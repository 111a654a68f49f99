// Overlap repulsion between two rigid convex polygons (MODEL.md section 3, paper eq. 2):
// F = Y A / L_c with 1/L_c = (1/r_i + 1/r_j)/2, perpendicular to the contact line P1P2, at its
// midpoint. More than two crossings: normal perpendicular to the sum of the chords, at the
// overlap's centroid. No crossing (containment): along the centre line, at the overlap's centroid.
#pragma once

#include "sim/clip.h"
#include "sim/vec2.h"

namespace fragsim {

enum class ContactKind { kNone, kTwoCrossings, kManyCrossings, kContained };

struct Contact {
  ContactKind kind = ContactKind::kNone;
  double area = 0;                // cm^2, overlap area A
  Vec2 normal = Vec2::Zero();     // unit, from i towards j: the force on j is +force * normal
  Vec2 point = Vec2::Zero();      // cm, where the force acts
  double force = 0;               // dyn, Y A / L_c (before damping)
  double stiffness = 0;           // dyn/cm, d force / d depth = Y |P1P2| / L_c (for damping)
};

// Relative area below which two polygons count as touching (numerical sliver of a shared side).
inline constexpr double kTouchingAreaFraction = 1e-10;
// Early outs treat a polygon lying outside an edge line of the other, up to this depth times
// sqrt(min_area), as touching: the overlap is then at most ~2.5e-12 min_area, below the above.
inline constexpr double kTouchingDepthFraction = 1e-12;

// a, b: world-frame CCW vertices; ca, cb: centroids; ra, rb: equal-area diameters (cm);
// min_area: the smaller polygon's area (cm^2); Y: dyn/cm^2.
// facing_edge: b's edge facing a, if known (bonded neighbours: their common side); then the
// separation early-out is skipped (the caller has tested it) and clipping starts at that edge.
bool compute_contact(const Vec2* a, int na, const Vec2& ca, double ra, const Vec2* b, int nb,
                     const Vec2& cb, double rb, double min_area, double Y, Contact* out, int facing_edge = -1);

}  // namespace fragsim
