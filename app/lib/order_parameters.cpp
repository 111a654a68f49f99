// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/lib/order_parameters.h"

#include <algorithm>
#include <cmath>
#include <functional>

namespace fragsim {

OrderParameters order_parameters(const std::vector<Fragment>& fragments, int beams, int intact_beams) {
  OrderParameters p;
  std::vector<double> mass;
  double total = 0;
  for (const Fragment& f : fragments) mass.push_back(f.mass), total += f.mass;
  std::sort(mass.begin(), mass.end(), std::greater<double>());
  if (total > 0 && !mass.empty()) {
    p.largest_fraction = mass[0] / total;
    if (mass.size() > 1) p.second_largest_fraction = mass[1] / total;
    double first = 0, second = 0;  // sum m_i and sum m_i^2 over i > 1
    for (size_t k = 1; k < mass.size(); ++k) first += mass[k], second += mass[k] * mass[k];
    if (first > 0) p.mean_mass_ratio = second / first / total;
  }
  p.damage = beams > 0 ? (beams - intact_beams) / static_cast<double>(beams) : 0.0;
  return p;
}

DamageProfile damage_profile(const Model& model, const std::vector<uint8_t>& beam_intact, const Vec2& impact) {
  DamageProfile d;
  const double width = model.cell;  // cm, one shell per lattice cell
  if (!(width > 0)) return d;
  std::vector<int> count, broken;
  for (int b = 0; b < model.beam_count; ++b) {
    const Vec2 mid = 0.5 * (model.initial_position[model.beam_i[b]] + model.initial_position[model.beam_j[b]]);
    const size_t shell = static_cast<size_t>((mid - impact).norm() / width);
    if (shell >= count.size()) count.resize(shell + 1, 0), broken.resize(shell + 1, 0);
    ++count[shell];
    broken[shell] += !beam_intact[b];
  }
  bool zone = true;  // still in the run of half-broken shells from the impact point
  for (size_t s = 0; s < count.size(); ++s) {
    d.shell_outer_cm.push_back((s + 1) * width);
    const double fraction = count[s] ? broken[s] / static_cast<double>(count[s]) : NAN;
    d.broken_fraction.push_back(fraction);
    // An empty shell (none near the point of contact, where the disc is narrow) does not end the zone.
    if (zone && count[s] > 0 && fraction < 0.5) zone = false;
    if (zone && count[s] > 0) d.depth_cm = (s + 1) * width;
  }
  return d;
}

}  // namespace fragsim
