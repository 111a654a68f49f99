// SPDX-License-Identifier: GPL-3.0-or-later
// Deterministic random numbers for the tests' generated cases (std's distributions are
// implementation-defined, so their numbers could change with the library).
#pragma once

#include <cstdint>
#include <random>

namespace fragsim {

class TestRandom {
 public:
  explicit TestRandom(uint64_t seed) : engine_(seed) {}
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform() * (hi - lo + 1)); }  // [lo, hi]

 private:
  std::mt19937_64 engine_;
};

}  // namespace fragsim
