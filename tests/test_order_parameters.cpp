// SPDX-License-Identifier: GPL-3.0-or-later
// The order parameters and the damage profile (app/lib/order_parameters.h), on masses and beams
// whose values are worked out by hand.
#include "app/lib/order_parameters.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/lattice.h"

namespace fragsim {
namespace {

Fragment of_mass(double m) {
  Fragment f;
  f.mass = m;
  return f;
}

// Masses 2, 5, 3 g (M = 10 g), 4 of 10 beams broken: M1/M = 0.5, M2/M = 0.3, the mean mass with
// the largest excluded (9 + 4) / (3 + 2) = 2.6 g, over M 0.26; damage 0.4.
TEST(OrderParameters, WorkedExample) {
  const OrderParameters p = order_parameters({of_mass(2), of_mass(5), of_mass(3)}, 10, 6);
  EXPECT_DOUBLE_EQ(p.largest_fraction, 0.5);
  EXPECT_DOUBLE_EQ(p.second_largest_fraction, 0.3);
  EXPECT_DOUBLE_EQ(p.mean_mass_ratio, 0.26);
  EXPECT_DOUBLE_EQ(p.damage, 0.4);
  // One fragment: M1/M = 1 and nothing else.
  const OrderParameters whole = order_parameters({of_mass(7)}, 10, 10);
  EXPECT_EQ(whole.largest_fraction, 1);
  EXPECT_EQ(whole.second_largest_fraction, 0);
  EXPECT_EQ(whole.mean_mass_ratio, 0);
  EXPECT_EQ(whole.damage, 0);
}

// Every beam whose initial midpoint lies within 3 cells of a point broken: the fully broken zone
// ends at the third shell's outer radius, 3 cells; with none broken it is 0.
TEST(OrderParameters, DamageDepthIsTheBrokenZonesRadius) {
  LatticeDef lattice;
  lattice.diameter = 16;
  const Model model = build_model(build_lattice(lattice), 5.0, 5e9, 1e10, lattice.cell);
  const Vec2 impact(0, -8);
  std::vector<uint8_t> intact(model.beam_count, 1);
  EXPECT_EQ(damage_profile(model, intact, impact).depth_cm, 0);
  for (int b = 0; b < model.beam_count; ++b) {
    const Vec2 mid = 0.5 * (model.initial_position[model.beam_i[b]] + model.initial_position[model.beam_j[b]]);
    if ((mid - impact).norm() < 3 * model.cell) intact[b] = 0;
  }
  const DamageProfile d = damage_profile(model, intact, impact);
  EXPECT_DOUBLE_EQ(d.depth_cm, 3 * model.cell);
  EXPECT_EQ(d.broken_fraction[3], 0);
  EXPECT_EQ(d.shell_outer_cm.size(), d.broken_fraction.size());
}

}  // namespace
}  // namespace fragsim
