// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/lib/run_rules.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace fragsim {

std::string non_finite_state(const World& world) {
  const State& st = world.state();
  // v * 0 is 0 for a finite v and NaN otherwise; summed in four chains (a single running sum is
  // one add after the other: 1 % of the explosion's run, where this is checked every step).
  double zero[4] = {0, 0, 0, 0};
  for (const auto* a : {&st.x[0], &st.y[0], &st.phi[0]}) {
    const double* v = a->data();
    const size_t n = a->size();
    size_t k = 0;
    for (; k + 4 <= n; k += 4)
      for (int c = 0; c < 4; ++c) zero[c] += v[k + c] * 0.0;
    for (; k < n; ++k) zero[0] += v[k] * 0.0;
  }
  if (zero[0] + zero[1] + zero[2] + zero[3] == 0) return "";
  int worst = 0;
  for (int k = 0; k < world.model().polygon_count; ++k)
    if (!std::isfinite(st.x[0][k]) || !std::isfinite(st.y[0][k]) || !std::isfinite(st.phi[0][k])) {
      worst = k;
      break;
    }
  return "polygon " + std::to_string(worst) + " has a non-finite position or angle";
}

double blow_up_energy_limit(const Scene& scene, bool driven) {
  if (driven) return INFINITY;
  const Model& m = scene.world->model();
  double stiffness = 0;  // erg, sum E S t l0 / 2 = sum alpha l0^2 / 2
  for (int b = 0; b < m.beam_count; ++b) stiffness += 0.5 * m.beam[b].alpha * m.beam_length[b] * m.beam_length[b];
  return 10 * std::max(scene.input_energy, 1e-20 * stiffness);
}

std::string energy_blow_up(const World& world, const Energies& e, double limit, double input_energy) {
  if (!(e.kinetic() + e.beam > limit)) return "";
  int worst = 0;
  double fastest = 0;
  for (int k = 0; k < world.model().polygon_count; ++k)
    if (world.velocity(k).norm() > fastest) fastest = world.velocity(k).norm(), worst = k;
  std::ostringstream what;
  what << "kinetic + elastic energy " << e.kinetic() + e.beam << " erg is over 10x the input " << input_energy
       << " erg (fastest: polygon " << worst << " at " << fastest << " cm/s)";
  return what.str();
}

}  // namespace fragsim
