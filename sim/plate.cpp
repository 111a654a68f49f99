// SPDX-License-Identifier: GPL-3.0-or-later
#include "sim/plate.h"

#include <algorithm>
#include <cmath>

#include "sim/clip.h"
#include "sim/model.h"
#include "sim/world.h"

namespace fragsim {

bool clip_by_plate(const Vec2* v, int n, const Plate& plate, PlateOverlap* out) {
  *out = PlateOverlap{};
  if (n < 3 || n > kMaxPolygonVertices) return false;
  double s[kMaxPolygonVertices];  // cm, heights of the vertices above the surface
  bool any_inside = false;
  for (int k = 0; k < n; ++k) {
    s[k] = plate.height(v[k]);
    any_inside |= s[k] < 0;
  }
  if (!any_inside) return false;
  // One Sutherland-Hodgman pass: the vertices inside (s < 0) and the two points where an edge
  // goes from s >= 0 to s < 0 (P1, entering) or back (P2, leaving). A convex polygon has two
  // such edges or none (wholly inside). In coordinates relative to the first vertex: a difference
  // of two doubles is rounded relative to itself, so the error scales with the polygon's size,
  // not with its distance from the origin.
  const Vec2 origin = v[0];
  Vec2 clipped[kMaxPolygonVertices + 2];  // relative to origin
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int next = k + 1 == n ? 0 : k + 1;
    const bool inside = s[k] < 0, next_inside = s[next] < 0;
    const Vec2 here = v[k] - origin;
    if (inside) clipped[m++] = here;
    if (inside != next_inside) {
      // The signs differ strictly (one < 0, one >= 0), so the denominator is not zero.
      const double t = s[k] / (s[k] - s[next]);
      const Vec2 p = here + t * ((v[next] - origin) - here);
      clipped[m++] = p;
      if (next_inside)
        out->first_crossing = origin + p;
      else
        out->second_crossing = origin + p;
      ++out->crossing_count;
    }
  }
  if (m < 3) return false;
  // Area and centroid (fan from the first clipped vertex).
  double twice_area = 0;
  Vec2 moment = Vec2::Zero();
  for (int k = 1; k + 1 < m; ++k) {
    const Vec2 a = clipped[k] - clipped[0], b = clipped[k + 1] - clipped[0];
    const double w = cross(a, b);
    twice_area += w;
    moment += w * (a + b);
  }
  if (!(twice_area > 0)) return false;
  out->area = 0.5 * twice_area;
  out->centroid = origin + clipped[0] + moment / (3 * twice_area);
  return true;
}

bool compute_plate_contact(const Vec2* v, int n, double r, double area, double Y, const Plate& plate, ContactLaw law,
                           Contact* out) {
  *out = Contact{};
  PlateOverlap overlap;
  if (!clip_by_plate(v, n, plate, &overlap)) return false;
  if (overlap.area <= kTouchingAreaFraction * area) return false;  // touching, as for pairs
  const double contact_length = 2 * r;                             // L_c: 1/L_c = (1/r + 0)/2
  out->area = overlap.area;
  out->normal = plate.normal;
  if (overlap.crossing_count == 2) {
    const double chord = (overlap.second_crossing - overlap.first_crossing).norm();  // |P1P2|, cm
    out->kind = ContactKind::kTwoCrossings;
    out->point = 0.5 * (overlap.first_crossing + overlap.second_crossing);
    if (law == ContactLaw::kPotential && chord > 1e-12 * r) {
      // V = k A^2 / 2, k = Y / (L_c h); dA/d(depth) = |P1P2| exactly (the overlap's boundary on
      // the fixed surface line), and the torque of the area's gradient is that of a force at the
      // midpoint of P1P2 (the surface points move with the polygon's rotation by their lever arm
      // along the line).
      const double h = kHexagonSide * contact_length;
      const double k = Y / (contact_length * h);
      out->force = k * overlap.area * chord;
      out->energy = 0.5 * k * overlap.area * overlap.area;
      out->stiffness = k * chord * chord;
      return true;
    }
    out->force = Y * overlap.area / contact_length;
    out->stiffness = Y * chord / contact_length;
    return true;
  }
  // Wholly inside the plate: no contact line; the paper's force at the overlap's centroid.
  out->kind = ContactKind::kContained;
  out->point = overlap.centroid;
  out->force = Y * overlap.area / contact_length;
  out->stiffness = Y * 2.0 * std::sqrt(overlap.area) / contact_length;
  return true;
}

void plate_candidates(const Model& model, const double* x, const double* y, const Plate& plate,
                      std::vector<int>* candidates) {
  candidates->clear();
  for (int k = 0; k < model.polygon_count; ++k)
    if (plate.height(Vec2(x[k], y[k])) < model.bounding_radius[k]) candidates->push_back(k);
}

PlatePass add_plate_forces(const Model& model, const State& state, const PhysicsDef& physics, const Plate& plate,
                           std::vector<int>* candidates, double* force_x, double* force_y, double* torque) {
  PlatePass pass;
  plate_candidates(model, state.x[0].data(), state.y[0].data(), plate, candidates);
  const bool damping = physics.damping_enabled && physics.contact_damping_ratio > 0;
  const double inv_dt = 1.0 / state.dt;
  Vec2 vertices[kMaxPolygonVertices];
  for (const int k : *candidates) {
    const int n = model.vertex_count(k);
    if (n > kMaxPolygonVertices) continue;
    const Vec2 centre(state.x[0][k], state.y[0][k]);
    const double c = std::cos(state.phi[0][k]), s = std::sin(state.phi[0][k]);
    for (int q = 0; q < n; ++q) vertices[q] = centre + rotate(model.local_vertices[model.vertex_begin[k] + q], c, s);
    Contact contact;
    if (!compute_plate_contact(vertices, n, model.equal_area_diameter[k], model.area[k], model.Y, plate,
                               physics.contact_law, &contact))
      continue;
    ++pass.contacts;
    const Vec2 arm = contact.point - centre;
    const Vec2 velocity = Vec2(state.x[1][k], state.y[1][k]) * inv_dt + state.phi[1][k] * inv_dt * perp(arm);
    const double separation_rate = velocity.dot(contact.normal);  // cm/s, > 0 when leaving the plate
    double f = contact.force;
    if (damping) {
      f -= 2.0 * physics.contact_damping_ratio * std::sqrt(contact.stiffness * model.mass[k]) * separation_rate;
      f = std::max(f, 0.0);  // damping never makes the contact attractive
    }
    const Vec2 force = f * contact.normal;
    force_x[k] += force.x();
    force_y[k] += force.y();
    torque[k] += cross(arm, force);
    pass.power += f * separation_rate;
    pass.energy += contact.energy;
  }
  return pass;
}

std::vector<double> plate_stability(const Model& model, ContactLaw law) {
  std::vector<double> omega2(model.polygon_count, 0.0);
  for (int k = 0; k < model.polygon_count; ++k) {
    if (!model.on_boundary[k]) continue;
    const int n = model.vertex_count(k);
    const Vec2* v = &model.local_vertices[model.vertex_begin[k]];  // centroid at 0
    const double contact_length = 2 * model.equal_area_diameter[k];
    for (int e = 0; e < n; ++e) {
      const Vec2 side = v[e + 1 == n ? 0 : e + 1] - v[e];
      const double length = side.norm();
      if (!(length > 0)) continue;
      const Vec2 normal = -Vec2(side.y(), -side.x()) / length;  // the plate's normal: into the polygon
      const Vec2 midpoint = v[e] + 0.5 * side;
      const double stiffness = law == ContactLaw::kPotential
                                   ? model.Y * length * length / (contact_length * kHexagonSide * contact_length)
                                   : model.Y * length / contact_length;
      // One spring along the normal at the midpoint: omega^2 = k (1/m + (arm x n)^2 / I).
      const double lever = cross(midpoint, normal);
      omega2[k] = std::max(omega2[k], stiffness * (1 / model.mass[k] + lever * lever / model.inertia[k]));
    }
  }
  return omega2;
}

}  // namespace fragsim
