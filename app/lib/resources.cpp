// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/lib/resources.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <sstream>

#include "app/lib/format.h"

namespace fragsim {

MemoryEstimate estimate_memory(const SceneDef& scene) {
  const LatticeDef& l = scene.lattice;
  const double area = l.shape == SolidShape::kDisc ? M_PI / 4 * l.diameter * l.diameter : l.width * l.height;
  MemoryEstimate e;
  e.polygons = area / (l.cell * l.cell);
  e.bytes = kBaseBytes + kBytesPerPolygon * e.polygons;
  return e;
}

double available_memory() {
  if (const char* fake = std::getenv("FRAGSIM_MEMORY_AVAILABLE")) return std::strtod(fake, nullptr);
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kilobytes = 0;
  std::string unit;
  while (in >> key >> kilobytes >> unit)
    if (key == "MemAvailable:") return kilobytes * 1024;
  return 0;
}

std::string format_bytes(double bytes) {
  if (bytes >= 1e9) return format_general(bytes / 1e9, 3) + " GB";
  return format_general(bytes / 1e6, 3) + " MB";
}

void check_memory(const Config& config, int runs, bool allow_large) {
  if (allow_large) return;
  const double available = available_memory();
  if (!(available > 0)) return;  // unknown: nothing to compare with
  const MemoryEstimate e = estimate_memory(config.scene);
  const double needed = e.bytes * std::max(1, runs);
  if (needed <= available) return;
  const bool disc = config.scene.lattice.shape == SolidShape::kDisc;
  std::ostringstream m;
  m << config.source << ": the solid has about " << format_general(e.polygons, 3) << " polygons, which need about "
    << format_bytes(needed) << " of memory" << (runs > 1 ? " for " + std::to_string(runs) + " runs at once" : "")
    << ", more than the " << format_bytes(available) << " available: check "
    << (disc ? "solid.diameter" : "solid.width and solid.height") << " and solid.cell, or pass --allow-large";
  throw ConfigError(m.str());
}

void check_memory(const std::vector<const Config*>& configs, int parallel, bool allow_large,
                  const std::string& source) {
  if (allow_large || configs.empty()) return;
  const double available = available_memory();
  if (!(available > 0)) return;  // unknown: nothing to compare with
  std::vector<std::pair<double, const Config*>> by_size;
  for (const Config* c : configs) by_size.emplace_back(estimate_memory(c->scene).bytes, c);
  std::sort(by_size.begin(), by_size.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const size_t at_once = std::min(by_size.size(), static_cast<size_t>(std::max(1, parallel)));
  double needed = 0;
  for (size_t k = 0; k < at_once; ++k) needed += by_size[k].first;
  if (needed <= available) return;
  const Config& largest = *by_size.front().second;
  const bool disc = largest.scene.lattice.shape == SolidShape::kDisc;
  std::ostringstream m;
  m << source << ": " << at_once << " runs at once (--threads " << at_once << ") need about " << format_bytes(needed)
    << " of memory (the largest solid has about " << format_general(estimate_memory(largest.scene).polygons, 3)
    << " polygons, " << format_bytes(by_size.front().first) << "), more than the " << format_bytes(available)
    << " available: pass a smaller --threads, check " << (disc ? "solid.diameter" : "solid.width and solid.height")
    << " and solid.cell, or pass --allow-large";
  throw ConfigError(m.str());
}

}  // namespace fragsim
