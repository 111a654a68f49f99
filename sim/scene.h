// SPDX-License-Identifier: GPL-3.0-or-later
// Scenes: a lattice, a material, the physics switches and an initial condition, as one
// definition (filled from a config file by app/config.cpp, or by code with the defaults below,
// which are the paper's parameters, Table "parameter values").
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sim/lattice.h"
#include "sim/world.h"

namespace fragsim {

enum class SceneKind { kExplosion, kImpact, kUniaxial, kPlate };

struct MaterialDef {
  double density = 5.0;  // g/cm^3, rho
  double E = 5e9;        // dyn/cm^2, beam Young modulus
  double Y = 1e10;       // dyn/cm^2, grain bulk Young modulus
};

// The explosion (paper section 3.2): the polygon at the centre is removed and its neighbours
// get radial velocities that share E0.
struct ExplosionDef {
  double energy = 5e9;  // erg, E0 given to the neighbours of the explosive polygon
};

// The impact (paper section 3.3): the polygon at the middle of the bottom side is the projectile.
struct ImpactDef {
  double speed = 4e4;  // cm/s, speed of the projectile polygon (400 m/s)
};

// Uniaxial loading along y (elastic moduli, paper Figs. 3-5): the boundary layers within `layer`
// of the top and bottom sides are driven apart (or together).
struct UniaxialDef {
  bool compression = false;
  double speed = 100;       // cm/s, final speed of each driven layer
  double ramp_time = 1e-4;  // s, from rest to that speed
  double layer = 1.0;       // cm, thickness of each driven layer
};

// A disc on a hard plate (Behera, Kun, McNamara & Herrmann 2005; docs/plate.md): the rigid
// frictionless plate (sim/plate.h) lies below the solid, its surface touching the solid's lowest
// vertex; every polygon starts with the same velocity, `speed` at `angle` from the plate's
// normal, towards the plate (the tangential part along +x).
struct PlateDef {
  double speed = 1e4;  // cm/s (100 m/s)
  double angle = 0;    // rad, from the normal
};

struct SceneDef {
  SceneKind kind = SceneKind::kExplosion;
  LatticeDef lattice;
  MaterialDef material;
  PhysicsDef physics;
  ExplosionDef explosion;  // read when kind is kExplosion
  ImpactDef impact;        // kImpact
  UniaxialDef uniaxial;    // kUniaxial
  PlateDef plate;          // kPlate
};

struct Scene {
  std::unique_ptr<World> world;
  Vec2 source = Vec2::Zero();  // cm, explosion centre or impact point (plate: the first point of contact)
  int driven_polygon = -1;     // the projectile (impact); -1 for the explosion
  std::vector<int> kicked;     // polygons given the initial velocity
  double input_energy = 0;     // erg, kinetic energy given at t = 0
  // Explosion: the kicked neighbours' speeds at t = 0, each neighbour counted once (unweighted).
  double kicked_mean_speed = 0;  // cm/s, mean of |v_k|
  double kicked_rms_speed = 0;   // cm/s, sqrt(mean of |v_k|^2)
  // Uniaxial: the driven layers (World groups 0 = bottom, 1 = top) and the free lateral sides.
  std::vector<int> bottom, top, left, right;
};

// Builds the lattice, removes the explosive polygon (explosion), sets the initial velocities
// and evaluates the initial forces. Throws std::invalid_argument on an impossible definition.
// threads: worker threads of the World (<= 0: all cores); results do not depend on it.
Scene build_scene(const SceneDef& def, int threads = 1);

}  // namespace fragsim
