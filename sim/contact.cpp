#include "sim/contact.h"

#include <cmath>

namespace fragsim {

bool compute_contact(const Vec2* a, int na, const Vec2& ca, double ra, const Vec2* b, int nb,
                     const Vec2& cb, double rb, double min_area, double Y, Contact* out) {
  *out = Contact{};
  ConvexOverlap overlap;
  if (!convex_overlap(a, na, b, nb, &overlap, kTouchingAreaFraction * min_area)) return false;
  const double inverse_length = 0.5 * (1.0 / ra + 1.0 / rb);  // 1/L_c
  const Vec2 centre_line = cb - ca;
  Vec2 normal;
  Vec2 point;
  double chord_length;
  if (overlap.crossing_count == 2) {
    const Vec2 chord = overlap.second_crossing - overlap.first_crossing;
    normal = perp(chord);
    point = 0.5 * (overlap.first_crossing + overlap.second_crossing);
    chord_length = chord.norm();
    out->kind = ContactKind::kTwoCrossings;
  } else if (overlap.crossing_count > 2) {
    normal = perp(overlap.chord_sum);
    point = overlap.centroid;
    chord_length = overlap.chord_sum.norm();
    out->kind = ContactKind::kManyCrossings;
  } else {
    normal = centre_line;
    point = overlap.centroid;
    chord_length = 2.0 * std::sqrt(overlap.area);  // no contact line: a length of the overlap
    out->kind = ContactKind::kContained;
  }
  double norm = normal.norm();
  if (!(norm > 1e-12 * (ra + rb))) {
    // Degenerate chord (or coincident centres): fall back to the centre line, then to x.
    normal = centre_line;
    norm = normal.norm();
    if (!(norm > 0)) {
      normal = Vec2(1, 0);
      norm = 1;
    }
  }
  normal /= norm;
  if (normal.dot(centre_line) < 0) normal = -normal;  // push j away from i
  out->area = overlap.area;
  out->normal = normal;
  out->point = point;
  out->force = Y * overlap.area * inverse_length;
  out->stiffness = Y * chord_length * inverse_length;
  return true;
}

}  // namespace fragsim
