// SPDX-License-Identifier: GPL-3.0-or-later
// Order parameters of the damage-fragmentation transition (Kun & Herrmann 1999; Behera et al.
// 2005; docs/plate.md#measured), from the fragments at the end of a run, and the plate's damage
// zone: summary.json's fragments block and plate block (docs/outputs.md#fragments).
#pragma once

#include <vector>

#include "sim/fragments.h"
#include "sim/model.h"

namespace fragsim {

struct OrderParameters {
  double largest_fraction = 0;         // M1 / M: the largest fragment's mass over the total
  double second_largest_fraction = 0;  // M2 / M (0 with one fragment)
  // The mean fragment mass with the largest excluded, over M: (sum_{i>1} m_i^2 / sum_{i>1} m_i) / M
  // (the second moment over the first, fragments sorted by mass; 0 with one fragment).
  double mean_mass_ratio = 0;
  double damage = 0;  // broken beams / beams
};
OrderParameters order_parameters(const std::vector<Fragment>& fragments, int beams, int intact_beams);

// The damage around an impact point, in the initial configuration: beams binned by the distance of
// their initial midpoint (between the two centroids) from `impact`, in shells one lattice cell
// wide; the broken fraction of each shell; and the depth of the damaged zone, the outer
// radius of the run of shells from the impact point in which at least half the beams are broken
// (0 when the first shell is not).
struct DamageProfile {
  std::vector<double> shell_outer_cm;   // cm
  std::vector<double> broken_fraction;  // per shell (NaN for an empty shell)
  double depth_cm = 0;
};
DamageProfile damage_profile(const Model& model, const std::vector<uint8_t>& beam_intact, const Vec2& impact);

}  // namespace fragsim
