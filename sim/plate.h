// SPDX-License-Identifier: GPL-3.0-or-later
// A rigid, frictionless plate (a half-plane) as a contact partner of every polygon
// (docs/plate.md; Behera, Kun, McNamara & Herrmann 2005). It uses the polygon pairs' overlap law
// (sim/contact.h) with the plate as a polygon of infinite size and mass:
// - the overlap is the polygon clipped by the half-plane, A its area;
// - P1, P2 are where the polygon's boundary crosses the plate's surface line: the contact line
//   lies on the surface, so the force is along the plate's normal (frictionless) and acts at the
//   midpoint of P1P2, under both laws;
// - 1/L_c = (1/r_i + 1/r_plate)/2 with r_plate -> infinity: L_c = 2 r_i;
// - paper law: F = Y A / L_c; potential law: V = Y A^2 / (2 L_c h) with h = kHexagonSide L_c
//   (the value for polygons that are not neighbours), F = -dV/d(depth) = Y A |P1P2| / (L_c h).
//   The plate is fixed, so V depends on the polygon's pose alone and the force (with its torque
//   from the midpoint, the exact gradient for a half-plane) is conservative;
// - a polygon wholly inside the plate (no crossing) gets the paper's force at its centroid
//   under both laws, as contained pairs do.
#pragma once

#include <vector>

#include "sim/contact.h"
#include "sim/vec2.h"

namespace fragsim {

struct Model;
struct PhysicsDef;
struct State;

struct Plate {
  Vec2 point = Vec2::Zero();  // cm, a point on the plate's surface line
  Vec2 normal = Vec2(0, 1);   // unit, out of the plate: the plate fills (x - point) . normal < 0
  // Signed height of x above the surface (cm; negative inside the plate).
  double height(const Vec2& x) const { return (x - point).dot(normal); }
};

// The overlap of a convex CCW polygon with the plate: the polygon clipped by the half-plane.
struct PlateOverlap {
  double area = 0;                      // cm^2, A
  Vec2 centroid = Vec2::Zero();         // cm, of the overlap (valid when area > 0)
  int crossing_count = 0;               // 2, or 0 when the polygon lies wholly in the plate
  Vec2 first_crossing = Vec2::Zero();   // P1: where the boundary (CCW) enters the plate
  Vec2 second_crossing = Vec2::Zero();  // P2: where it leaves it
};

// Clips polygon v (n vertices, CCW, world frame) by the plate. Returns false (area 0) when the
// polygon does not reach into the plate with positive area. Exact up to round-off.
bool clip_by_plate(const Vec2* v, int n, const Plate& plate, PlateOverlap* out);

// The contact force of polygon v on the plate (see the header comment). r: its equal-area diameter
// (cm); area: its area (cm^2), for the touching tolerance kTouchingAreaFraction; Y: dyn/cm^2.
// out->normal is the plate's normal and the force on the polygon is +out->force * out->normal
// (the plate takes none: it is fixed). Returns false when there is no contact.
bool compute_plate_contact(const Vec2* v, int n, double r, double area, double Y, const Plate& plate, ContactLaw law,
                           Contact* out);

// Polygons whose bounding circle (centroid, bounding radius) reaches the plate: the plate's
// broad phase, over the positions x, y [polygon_count], into `candidates` in id order.
void plate_candidates(const Model& model, const double* x, const double* y, const Plate& plate,
                      std::vector<int>* candidates);

// The result of the plate pass.
struct PlatePass {
  int contacts = 0;   // polygons in contact with the plate
  double power = 0;   // erg/s, sum of force . (velocity of the force point): > 0 while separating
  double energy = 0;  // erg, sum of V (potential law; 0 under the paper's)
};

// Adds the plate's forces and torques to force_x, force_y, torque [polygon_count] at the state's
// (predicted) positions, angles and velocities, polygon by polygon in id order (deterministic).
// Damping (physics.damping_enabled, contact_damping_ratio) as for polygon pairs, with the
// polygon's mass as the reduced mass. candidates: scratch.
PlatePass add_plate_forces(const Model& model, const State& state, const PhysicsDef& physics, const Plate& plate,
                           std::vector<int>* candidates, double* force_x, double* force_y, double* torque);

// Stability estimate of the plate contacts (docs/model.md#stability): for each boundary polygon,
// the largest omega^2 (1/s^2) of it resting with one of its sides flat on the plate, stiffness
// Y S / L_c (paper law) or Y S^2 / (L_c h) (potential law) at the side's midpoint. [polygon_count],
// 0 for interior polygons.
std::vector<double> plate_stability(const Model& model, ContactLaw law);

}  // namespace fragsim
