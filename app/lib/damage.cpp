// SPDX-License-Identifier: GPL-3.0-or-later
// Sections: one run's map | its outputs | a sweep's figures | the report.
#include "app/lib/damage.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "app/lib/format.h"

namespace fragsim {

// ---------------------------------------------------------------- one run's map

double mirror_radius(const std::vector<double>& beam_radius, const std::vector<uint8_t>& broken) {
  std::vector<size_t> order(beam_radius.size());
  std::iota(order.begin(), order.end(), size_t{0});
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return beam_radius[a] < beam_radius[b]; });
  double mirror = 0;
  size_t inside = 0, broken_inside = 0;
  for (size_t k = 0; k < order.size(); ++k) {
    ++inside;
    broken_inside += broken[order[k]] != 0;
    // Beams at the same radius are all inside or all outside.
    if (k + 1 < order.size() && beam_radius[order[k + 1]] == beam_radius[order[k]]) continue;
    // A relative 1e-12 of slack: 9 of 10 is 90 % whatever the rounding of 0.9 * 10.
    if (broken_inside >= kMirrorBrokenFraction * inside * (1 - 1e-12)) mirror = beam_radius[order[k]];
  }
  return mirror;
}

DamageMap damage_map(const std::vector<double>& beam_radius, const std::vector<uint8_t>& broken,
                     const std::vector<double>& polygon_radius, const std::vector<double>& mass,
                     const std::vector<uint8_t>& single, double radius, int rings) {
  DamageMap map;
  map.radius = radius;
  map.rings.resize(rings);
  for (int k = 0; k < rings; ++k)
    map.rings[k].r_low = radius * k / rings, map.rings[k].r_high = radius * (k + 1) / rings;
  auto ring_of = [&](double r) { return std::clamp(static_cast<int>(std::floor(r / radius * rings)), 0, rings - 1); };
  for (size_t b = 0; b < beam_radius.size(); ++b) {
    DamageRing& ring = map.rings[ring_of(beam_radius[b])];
    ++ring.beams;
    ring.broken += broken[b] != 0;
  }
  for (size_t p = 0; p < polygon_radius.size(); ++p) {
    DamageRing& ring = map.rings[ring_of(polygon_radius[p])];
    ++ring.polygons;
    ring.mass += mass[p];
    if (single[p]) ring.single_mass += mass[p];
  }
  map.mirror_radius = mirror_radius(beam_radius, broken);
  return map;
}

DamageMap damage_map(const World& world, const std::vector<int>& label, const std::vector<Fragment>& fragments,
                     Vec2 centre, double radius) {
  const Model& model = world.model();
  std::vector<double> beam_radius(model.beam_count), polygon_radius(model.polygon_count);
  std::vector<uint8_t> broken(model.beam_count), single(model.polygon_count);
  for (int b = 0; b < model.beam_count; ++b) {
    const Vec2 mid = 0.5 * (model.initial_position[model.beam_i[b]] + model.initial_position[model.beam_j[b]]);
    beam_radius[b] = (mid - centre).norm();
    broken[b] = !world.state().beam_intact[b];
  }
  for (int p = 0; p < model.polygon_count; ++p) {
    polygon_radius[p] = (model.initial_position[p] - centre).norm();
    single[p] = fragments[label[p]].polygons == 1;
  }
  return damage_map(beam_radius, broken, polygon_radius, model.mass, single, radius);
}

// ---------------------------------------------------------------- its outputs

namespace {

// A fraction, or none where the ring holds nothing to take it of.
std::optional<double> ratio(double part, double whole) {
  return whole > 0 ? std::optional<double>(part / whole) : std::nullopt;
}

struct RingRow {
  int index = 0;
  double radius = 1;  // cm, R
  DamageRing ring;
};

void ring_columns(CsvRow& r, const RingRow& row) {
  const DamageRing& g = row.ring;
  r("ring", row.index)("r_over_R_low", g.r_low / row.radius)("r_over_R_high", g.r_high / row.radius)(
      "r_low_cm", g.r_low)("r_high_cm", g.r_high)("beams", g.beams)("broken_beams", g.broken)(
      "broken_fraction", ratio(g.broken, g.beams))("polygons", g.polygons)("mass_g", g.mass)(
      "single_mass_g", g.single_mass)("single_mass_fraction", ratio(g.single_mass, g.mass));
}

}  // namespace

std::string damage_csv(const DamageMap& map) {
  std::vector<RingRow> rows;
  for (size_t k = 0; k < map.rings.size(); ++k) rows.push_back({static_cast<int>(k), map.radius, map.rings[k]});
  return csv_text(rows, ring_columns);
}

nlohmann::ordered_json damage_json(const DamageMap& map) {
  const DamageRing outer = map.rings.empty() ? DamageRing{} : map.rings.back();
  auto null_or = [](std::optional<double> v) { return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(); };
  return {{"radius_cm", map.radius},
          {"rings", map.rings.size()},
          {"mirror_radius_cm", map.mirror_radius},
          {"mirror_broken_fraction", kMirrorBrokenFraction},
          {"outer_ring_broken_fraction", null_or(ratio(outer.broken, outer.beams))},
          {"outer_ring_single_mass_fraction", null_or(ratio(outer.single_mass, outer.mass))}};
}

// ---------------------------------------------------------------- a sweep's figures

std::optional<ExplosionFigures> explosion_figures(const nlohmann::json& summary) {
  if (!summary.contains("damage") || !summary.contains("explosion") || !summary.contains("fragments"))
    return std::nullopt;
  const nlohmann::json &d = summary["damage"], &e = summary["explosion"], &f = summary["fragments"];
  auto number = [](const nlohmann::json& j, const char* key) {
    return j.contains(key) && j[key].is_number() ? j[key].get<double>() : NAN;
  };
  ExplosionFigures x;
  x.multi = number(f, "multi");
  x.singles = number(f, "singles");
  x.largest = number(f, "largest_mass_g");
  x.mirror_radius = number(d, "mirror_radius_cm");
  x.outer_broken = number(d, "outer_ring_broken_fraction");
  x.mean_speed = number(e, "initial_mean_speed_cm_per_s");
  x.rms_speed = number(e, "initial_rms_speed_cm_per_s");
  return x;
}

// ---------------------------------------------------------------- the report

namespace {

// The mean of one figure over a point's runs, and its standard error (NaN with one run).
struct MeanError {
  double mean = NAN, error = NAN;
};
MeanError over_runs(const std::vector<ExplosionFigures>& runs, double ExplosionFigures::*figure) {
  MeanError m;
  const double n = static_cast<double>(runs.size());
  if (runs.empty()) return m;
  double sum = 0, square = 0;
  for (const ExplosionFigures& r : runs) sum += r.*figure;
  m.mean = sum / n;
  for (const ExplosionFigures& r : runs) square += (r.*figure - m.mean) * (r.*figure - m.mean);
  if (runs.size() > 1) m.error = std::sqrt(square / (n - 1) / n);
  return m;
}

std::string with_error(const MeanError& m, int digits) {
  if (!std::isfinite(m.error)) return format_fixed(m.mean, digits);
  return format_fixed(m.mean, digits) + " ± " + format_fixed(m.error, digits);
}

std::string row(const std::vector<std::string>& cells) {
  std::string out = "|";
  for (const std::string& c : cells) out += " " + c + " |";
  return out + "\n";
}

constexpr const char* kDamageIntro =
    "## Breaking in compression: stretch against all\n\n"
    "The paper (its Fig. 8) describes breaking in compression (breaking.mode = all) as giving only a few small "
    "fragments besides the single polygons, a few much larger ones, a larger mirror spot and less damage in the "
    "outer region. Each figure is the mean over a point's seeds ± its standard error over seeds. Mirror radius: "
    "the largest radius (from the explosion centre, beam midpoints in the initial state) within which at least "
    "90 % of the beams are broken. Outer ring: the beams whose midpoint starts at 0.9 R to R (damage.csv's last "
    "ring). beta_mle and LLR (power law against exponential, > 0 favours the power law; Vuong's p) are the "
    "pooled fit of the fragments of 2+ polygons above x_min.\n\n"
    "| point | breaking.mode | seeds | fragments (2+ polygons) per run | singles per run | largest fragment (g) "
    "| mirror radius (cm) | outer-ring broken fraction | beta_mle | LLR (p) |\n"
    "|---|---|---|---|---|---|---|---|---|---|\n";

constexpr const char* kChecksIntro =
    "\nThe paper's statements, checked: a statement holds where the difference of the means, all minus "
    "stretch, has the stated sign and exceeds two combined standard errors; it fails where it has the other "
    "sign beyond two; it is unresolved in between.\n\n";

std::string point_row(const DamagePoint& p) {
  auto figure = [&](double ExplosionFigures::*f, int digits) { return with_error(over_runs(p.runs, f), digits); };
  return row({p.label, p.mode_all ? "all" : "stretch", std::to_string(p.runs.size()),
              figure(&ExplosionFigures::multi, 1), figure(&ExplosionFigures::singles, 1),
              figure(&ExplosionFigures::largest, 0), figure(&ExplosionFigures::mirror_radius, 2),
              figure(&ExplosionFigures::outer_broken, 3), p.fit_valid ? format_fixed(p.beta, 2) : "-",
              p.fit_valid ? format_fixed(p.llr, 1) + " (" + format_general(p.llr_p, 3) + ")" : "-"});
}

// One statement: "all" should be larger (sign +1) or smaller (-1) than "stretch" in `figure`.
std::string check(const char* statement, const DamagePoint& all, const DamagePoint& stretch,
                  double ExplosionFigures::*figure, int sign, int digits) {
  const MeanError a = over_runs(all.runs, figure), s = over_runs(stretch.runs, figure);
  const double difference = a.mean - s.mean;
  const double error = std::hypot(a.error, s.error);
  std::string verdict;
  if (!std::isfinite(difference))
    verdict = "not measured";
  else if (!std::isfinite(error))
    verdict = std::string(sign * difference > 0 ? "holds by the means" : "fails by the means") +
              " (one seed: no standard error to judge by)";
  else if (sign * difference > 2 * error)
    verdict = "holds";
  else if (sign * difference < -2 * error)
    verdict = "fails";
  else
    verdict = "unresolved (within two standard errors)";
  const std::string sigmas =
      std::isfinite(error) && error > 0 ? ", " + format_fixed(difference / error, 1) + " SE" : "";
  return "  - " + std::string(statement) + ": " + verdict + " (all " + format_fixed(a.mean, digits) + ", stretch " +
         format_fixed(s.mean, digits) + "; difference " + format_fixed(difference, digits) + sigmas + ").\n";
}

}  // namespace

std::string damage_report(const std::vector<DamagePoint>& points) {
  std::vector<std::pair<const DamagePoint*, const DamagePoint*>> pairs;  // all, stretch
  for (const DamagePoint& all : points) {
    if (!all.mode_all || all.runs.empty()) continue;
    const auto stretch = std::find_if(points.begin(), points.end(), [&](const DamagePoint& p) {
      return !p.mode_all && !p.runs.empty() && p.pair_key == all.pair_key;
    });
    if (stretch != points.end()) pairs.emplace_back(&all, &*stretch);
  }
  if (pairs.empty()) return "";
  std::string out = kDamageIntro;
  for (const auto& [all, stretch] : pairs) out += point_row(*stretch) + point_row(*all);
  out += kChecksIntro;
  using F = ExplosionFigures;
  for (const auto& [all, stretch] : pairs) {
    out += "- " + all->label + " against " + stretch->label + ":\n";
    out += check("fewer fragments of 2+ polygons (\"only a few small fragments besides the single polygons\")", *all,
                 *stretch, &F::multi, -1, 1);
    out += check("a larger largest fragment (\"a few much larger ones\")", *all, *stretch, &F::largest, +1, 0);
    out += check("a larger mirror radius (\"a larger mirror spot\")", *all, *stretch, &F::mirror_radius, +1, 2);
    out += check("a smaller outer-ring broken fraction (\"less damage in the outer region\")", *all, *stretch,
                 &F::outer_broken, -1, 3);
  }
  return out + "\n";
}

std::string speed_report(const std::vector<DamagePoint>& points) {
  std::string out;
  for (const DamagePoint& p : points) {
    if (p.runs.empty()) continue;
    const MeanError mean = over_runs(p.runs, &ExplosionFigures::mean_speed);
    const MeanError rms = over_runs(p.runs, &ExplosionFigures::rms_speed);
    // m/s, as the paper quotes its "average initial speed 200 m/s".
    const MeanError mean_m{mean.mean / 100, mean.error / 100}, rms_m{rms.mean / 100, rms.error / 100};
    out += row({p.label, std::to_string(p.runs.size()), with_error(mean_m, 1), with_error(rms_m, 1),
                p.fit_valid ? format_fixed(p.beta, 2) : "-"});
  }
  if (out.empty()) return "";
  return "## The explosion's initial speeds\n\n"
         "The explosive's neighbours' speeds at t = 0, each neighbour counted once, mean over seeds ± standard "
         "error (the paper: \"average initial speed 200 m/s\" at E0 = 5e9 erg; docs/model.md#explosion).\n\n"
         "| point | seeds | mean speed (m/s) | RMS speed (m/s) | beta_mle |\n|---|---|---|---|---|\n" +
         out + "\n";
}

}  // namespace fragsim
