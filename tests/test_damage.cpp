// SPDX-License-Identifier: GPL-3.0-or-later
// Damage maps (app/lib/damage.h): the rings, the mirror radius, and a World's map.
#include "app/lib/damage.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "app/lib/config.h"
#include "sim/scene.h"

namespace fragsim {
namespace {

// A constructed state, R = 10 cm in 10 rings of 1 cm. Beams at 0.5 and 0.7 cm (broken) fill ring
// 0; 1.0 cm (the lower edge: ring 1, rings are [low, high)) broken and 1.8 cm intact fill ring 1;
// 9.5 cm intact and 12 cm (beyond R: counted in the outer ring) broken fill ring 9. Polygons:
// 0.3 cm (2 g, single) and 0.6 cm (3 g) in ring 0; 9.9 cm (1 g, single) and 10.5 cm (4 g) in
// ring 9. The expected fractions are the counts' ratios.
TEST(Damage, RingsCountBrokenBeamsAndSingleMass) {
  const std::vector<double> beam_radius = {0.5, 0.7, 1.0, 1.8, 9.5, 12.0};
  const std::vector<uint8_t> broken = {1, 1, 1, 0, 0, 1};
  const std::vector<double> polygon_radius = {0.3, 0.6, 9.9, 10.5}, mass = {2, 3, 1, 4};
  const std::vector<uint8_t> single = {1, 0, 1, 0};
  const DamageMap map = damage_map(beam_radius, broken, polygon_radius, mass, single, 10.0);
  ASSERT_EQ(map.rings.size(), 10u);
  EXPECT_EQ(map.rings[0].beams, 2);
  EXPECT_EQ(map.rings[0].broken, 2);
  EXPECT_EQ(map.rings[1].beams, 2);
  EXPECT_EQ(map.rings[1].broken, 1);
  EXPECT_EQ(map.rings[9].beams, 2);
  EXPECT_EQ(map.rings[9].broken, 1);
  for (int k = 2; k < 9; ++k) EXPECT_EQ(map.rings[k].beams, 0) << k;
  EXPECT_DOUBLE_EQ(map.rings[3].r_low, 3.0);
  EXPECT_DOUBLE_EQ(map.rings[3].r_high, 4.0);
  EXPECT_EQ(map.rings[0].polygons, 2);
  EXPECT_DOUBLE_EQ(map.rings[0].mass, 5.0);
  EXPECT_DOUBLE_EQ(map.rings[0].single_mass, 2.0);
  EXPECT_DOUBLE_EQ(map.rings[9].mass, 5.0);
  EXPECT_DOUBLE_EQ(map.rings[9].single_mass, 1.0);
  // Cumulative broken fractions by radius: 1, 1, 1, 3/4, 3/5, 4/6: the last at least 90 % is 1.0 cm.
  EXPECT_EQ(map.mirror_radius, 1.0);
  const auto json = damage_json(map);
  EXPECT_DOUBLE_EQ(json["outer_ring_broken_fraction"].get<double>(), 0.5);
  EXPECT_DOUBLE_EQ(json["outer_ring_single_mass_fraction"].get<double>(), 0.2);
  EXPECT_EQ(json["mirror_radius_cm"].get<double>(), 1.0);
  // damage.csv: ring 1's broken fraction 1/2, ring 0's single mass fraction 2/5; an empty ring
  // leaves its fractions empty.
  const std::string csv = damage_csv(map);
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "ring,r_over_R_low,r_over_R_high,r_low_cm,r_high_cm,beams,broken_beams,broken_fraction,polygons,mass_g,"
            "single_mass_g,single_mass_fraction");
  EXPECT_NE(csv.find("\n1,0.10000000000000001,0.20000000000000001,1,2,2,1,0.5,0,0,0,\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0,0,0.10000000000000001,0,1,2,2,1,2,5,2,0.40000000000000002\n"), std::string::npos) << csv;
}

// The mirror radius: the largest r within which at least 90 % of the beams are broken.
TEST(Damage, MirrorRadiusIsWhereTheCumulativeFractionLastReaches90Percent) {
  const std::vector<double> r = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  // 9 of 10 broken, the intact one at 5: 4/5 = 0.8 at r = 5 but 9/10 = 0.9 at r = 10 (exactly 90 %).
  EXPECT_EQ(mirror_radius(r, {1, 1, 1, 1, 0, 1, 1, 1, 1, 1}), 10.0);
  // Cumulative 1, 1, 1, 1, 0.8, 0.67, 0.71, 0.75, 0.78, 0.8: the last at 90 % is r = 4.
  EXPECT_EQ(mirror_radius(r, {1, 1, 1, 1, 0, 0, 1, 1, 1, 1}), 4.0);
  EXPECT_EQ(mirror_radius(r, {0, 1, 1, 1, 1, 1, 1, 1, 1, 1}), 10.0);  // 9/10 at the edge
  EXPECT_EQ(mirror_radius(r, {0, 0, 1, 1, 1, 1, 1, 1, 1, 1}), 0.0);   // never 90 %: 8/10 at best
  EXPECT_EQ(mirror_radius(r, std::vector<uint8_t>(10, 0)), 0.0);
  EXPECT_EQ(mirror_radius({}, {}), 0.0);
  // Beams at one radius are inside or outside together: 1 of 2 at r = 1 is 50 %.
  EXPECT_EQ(mirror_radius({1, 1, 2}, {1, 0, 1}), 0.0);
  // The order of the input does not matter.
  EXPECT_EQ(mirror_radius({4, 3, 2, 1}, {1, 0, 1, 1}), 2.0);
}

// A World's map: a 16 cm disc (R = 8 cm, rings of 0.8 cm) with every beam whose midpoint starts
// within 4 cm of the explosion centre broken, and the rest intact: rings 0-4 (to 4 cm) are wholly
// broken, rings 5-9 not at all.
TEST(Damage, WorldMapFollowsTheBrokenBeams) {
  const Config c = load_config(resolve_scene_path("explosion"), {"solid.diameter=16"});
  Scene scene = build_scene(c.scene);
  World& world = *scene.world;
  const Model& m = world.model();
  State state = world.state();
  int broken_count = 0;
  for (int b = 0; b < m.beam_count; ++b) {
    const Vec2 mid = 0.5 * (m.initial_position[m.beam_i[b]] + m.initial_position[m.beam_j[b]]);
    state.beam_intact[b] = (mid - scene.source).norm() >= 4.0;
    broken_count += !state.beam_intact[b];
  }
  ASSERT_GT(broken_count, 20);
  world.restore(state, world.counters());
  std::vector<int> label;
  const int count = label_fragments(m.polygon_count, m.beam_i, m.beam_j, world.state().beam_intact, &label);
  const DamageMap map = damage_map(world, label, measure_fragments(world, label, count), scene.source, 8.0);
  double last_broken = 0, last = 0;  // cm, the largest beam radius broken, and of all
  for (int b = 0; b < m.beam_count; ++b) {
    const double r = (0.5 * (m.initial_position[m.beam_i[b]] + m.initial_position[m.beam_j[b]]) - scene.source).norm();
    last = std::max(last, r);
    if (!world.state().beam_intact[b]) last_broken = std::max(last_broken, r);
  }
  for (int k = 0; k < 10; ++k) {
    const DamageRing& ring = map.rings[k];
    if (k > 0) {  // ring 0 (0.8 cm) may lie inside the explosive's neighbours
      ASSERT_GT(ring.beams, 0) << k;
    }
    EXPECT_EQ(ring.broken, k < 5 ? ring.beams : 0) << k;
  }
  // The outer ring's polygons all keep their beams: none is a single.
  EXPECT_GT(map.rings[1].mass, 0.0);
  EXPECT_EQ(map.rings[9].single_mass, 0.0);
  // Every beam within last_broken is broken (100 %): the mirror radius is at least that, and the
  // intact beams beyond bring the cumulative fraction under 90 % before the edge.
  EXPECT_GE(map.mirror_radius, last_broken);
  EXPECT_LT(map.mirror_radius, last);
}

}  // namespace
}  // namespace fragsim

namespace fragsim {
namespace {

// The report's checks of the paper's statements on mode "all": a pair of points (equal
// pair_key) of two runs each. Fragments of 2+ polygons: all 10, 12 (mean 11, SE 1) against
// stretch 30, 32 (mean 31, SE 1): fewer by 20, 14 combined SE: holds. Largest: all 100, 102
// against 90, 140: +14 with SE hypot(1, 25): unresolved. Mirror: all 2, 2 against 5, 5: smaller,
// with SE 0 each: fails. Outer ring: all 0.1 against 0.5, SE 0: holds. A point without a partner is left out.
TEST(Damage, ReportChecksThePapersStatements) {
  auto figures = [](double multi, double largest, double mirror, double outer) {
    ExplosionFigures f;
    f.multi = multi, f.largest = largest, f.mirror_radius = mirror, f.outer_broken = outer;
    return f;
  };
  DamagePoint all{"all", true, "key", {figures(10, 100, 2, 0.1), figures(12, 102, 2, 0.1)}, true, 1.5, -3.0, 0.01};
  DamagePoint stretch{"stretch", false, "key", {figures(30, 90, 5, 0.5), figures(32, 140, 5, 0.5)},
                      true,      2.0,   4.0,   0.2};
  DamagePoint alone{"alone", true, "other", {figures(1, 1, 1, 1)}, false, 0, 0, 0};
  const std::string report = damage_report({stretch, all, alone});
  EXPECT_NE(report.find("fewer fragments of 2+ polygons (\"only a few small fragments besides the single polygons\"): "
                        "holds (all 11.0, stretch 31.0; difference -20.0, -14.1 SE)"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("a larger largest fragment (\"a few much larger ones\"): unresolved"), std::string::npos);
  EXPECT_NE(report.find("a larger mirror radius (\"a larger mirror spot\"): fails"), std::string::npos) << report;
  EXPECT_NE(report.find("less damage in the outer region\"): holds"), std::string::npos);  // 0.1 vs 0.5, SE 0
  EXPECT_EQ(report.find("alone"), std::string::npos);
  EXPECT_EQ(damage_report({all, alone}), "");  // no pair
}

}  // namespace
}  // namespace fragsim
