// SPDX-License-Identifier: GPL-3.0-or-later
// What a run will need before it is built: the memory estimate that refuses a solid too large
// for the machine (a typo of solid.diameter = 4000 for 40 would build 1.1e7 polygons).
#pragma once

#include <string>
#include <vector>

#include "app/lib/config.h"

namespace fragsim {

// Peak resident memory per polygon of a run, measured with /usr/bin/time -v on `fragsim run
// explosion --set solid.diameter=380 --set run.t_max=1e-5` (99,034 polygons, 313 MB: 3.2 KB per
// polygon, the lattice build included), rounded up; plus the program's own base.
inline constexpr double kBytesPerPolygon = 3300;
inline constexpr double kBaseBytes = 64e6;

struct MemoryEstimate {
  double polygons = 0;  // area / cell^2
  double bytes = 0;     // peak resident memory of one run
};
MemoryEstimate estimate_memory(const SceneDef& scene);

// MemAvailable of /proc/meminfo, in bytes (0 if unknown); FRAGSIM_MEMORY_AVAILABLE (bytes)
// replaces it when set, so a test can fake a small machine.
double available_memory();

// Throws ConfigError when `runs` runs at once would need more memory than is available, naming
// the estimate, the limit and the keys to change; allow_large (--allow-large) skips the check.
void check_memory(const Config& config, int runs, bool allow_large);
// The same for a sweep: its `parallel` largest runs at once (each estimated on its own solid),
// naming --threads as the knob besides the solid's keys; `source` (the sweep file) leads the message.
void check_memory(const std::vector<const Config*>& configs, int parallel, bool allow_large, const std::string& source);

// "1.5 GB", "320 MB".
std::string format_bytes(double bytes);

}  // namespace fragsim
