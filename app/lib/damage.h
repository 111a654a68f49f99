// SPDX-License-Identifier: GPL-3.0-or-later
// Damage maps of an explosion, for the paper's statements on breaking in compression (mode
// "all", its Fig. 8): "only a few small fragments besides the single polygons, a few much larger
// ones, a larger mirror spot, and less damage in the outer region" (issue #22).
//
//   damage_map        one run: rings of r/R, broken beams and mass in single polygons per ring,
//                     and the mirror radius (damage.csv, summary.json's "damage")
//   explosion_figures one run's figures for the sweep report, read back from its summary.json
//   damage_report     the sweep report's table of stretch against all, with the paper's four
//                     statements checked against it
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/fragments.h"
#include "sim/vec2.h"
#include "sim/world.h"

namespace fragsim {

constexpr int kDamageRings = 10;               // rings of equal width in r/R, 0 to 1
constexpr double kMirrorBrokenFraction = 0.9;  // the mirror spot: at least 90 % of beams broken

struct DamageRing {
  double r_low = 0, r_high = 0;  // cm, from the explosion centre
  int beams = 0, broken = 0;     // beams whose midpoint starts in the ring, and those broken
  int polygons = 0;              // polygons whose centroid starts in the ring
  double mass = 0;               // g, their mass
  double single_mass = 0;        // g, the part in fragments of one polygon
};

struct DamageMap {
  double radius = 0;  // cm, R: the solid's radius
  std::vector<DamageRing> rings;
  // cm: the largest beam radius r such that at least kMirrorBrokenFraction of the beams with
  // radius <= r are broken (0 when no such beam): the radius within which 90 % of beams are
  // broken, read literally. Not quantised by the rings.
  double mirror_radius = 0;
};

// Radii are distances from `centre` in the initial configuration; a radius beyond R is counted in
// the outer ring. beam_radius, broken: per beam; polygon_radius, mass, single: per polygon.
DamageMap damage_map(const std::vector<double>& beam_radius, const std::vector<uint8_t>& broken,
                     const std::vector<double>& polygon_radius, const std::vector<double>& mass,
                     const std::vector<uint8_t>& single, double radius, int rings = kDamageRings);
// The same from a World: a beam's radius is that of the midpoint of its two polygons' initial
// centroids; label is each polygon's fragment, fragments their measures (sim/fragments.h).
DamageMap damage_map(const World& world, const std::vector<int>& label, const std::vector<Fragment>& fragments,
                     Vec2 centre, double radius);
// The mirror radius alone (DamageMap::mirror_radius), from the beams.
double mirror_radius(const std::vector<double>& beam_radius, const std::vector<uint8_t>& broken);

// damage.csv (docs/outputs.md#damage) and summary.json's "damage" block.
std::string damage_csv(const DamageMap& map);
nlohmann::ordered_json damage_json(const DamageMap& map);

// One explosion run's figures for the sweep report, from its summary.json.
struct ExplosionFigures {
  double multi = 0, singles = 0;         // fragments of 2+ polygons, of one polygon
  double largest = 0;                    // g, the largest fragment
  double mirror_radius = 0;              // cm
  double outer_broken = 0;               // broken fraction of the outer ring
  double mean_speed = 0, rms_speed = 0;  // cm/s, the kicked neighbours' at t = 0
};
// nullopt when the summary has no "damage" block (not an explosion, or made before it existed).
std::optional<ExplosionFigures> explosion_figures(const nlohmann::json& summary);

// One point of a sweep as the damage report sees it.
struct DamagePoint {
  std::string label;      // "explosion, all: breaking.t_eps = 0.03"
  bool mode_all = false;  // breaking.mode = "all"
  std::string pair_key;   // equal for points that differ only in breaking.mode
  std::vector<ExplosionFigures> runs;
  bool fit_valid = false;
  double beta = 0, llr = 0, llr_p = 0;  // the pooled fit of 2+ polygon fragments (statistics.h)
};
// "## Breaking in compression: stretch against all" with its table and the checks of the paper's
// statements, for each pair of points (one "stretch", one "all", equal pair_key); "" without a
// pair.
std::string damage_report(const std::vector<DamagePoint>& points);
// "## The explosion's initial speeds": the kicked neighbours' mean and RMS speed per point with
// beta_mle; "" when no point has explosion runs.
std::string speed_report(const std::vector<DamagePoint>& points);

}  // namespace fragsim
