// Config files and overrides (app/config.h): defaults, errors that name file, line, key, value.
#include "app/config.h"

#include <gtest/gtest.h>

#include <cmath>

namespace fragsim {
namespace {

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  try {
    parse_config(text, "test.toml", sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// The shipped scenes carry the paper's Table "parameter values".
TEST(Config, ExplosionSceneHasPaperParameters) {
  const Config c = load_config(resolve_scene_path("explosion"));
  EXPECT_EQ(c.scene.kind, SceneKind::kExplosion);
  EXPECT_EQ(c.scene.lattice.shape, SolidShape::kDisc);
  EXPECT_EQ(c.scene.material.density, 5.0);
  EXPECT_EQ(c.scene.material.Y, 1e10);
  EXPECT_EQ(c.scene.material.E, 5e9);
  EXPECT_EQ(c.scene.physics.dt, 1e-6);
  EXPECT_EQ(c.scene.lattice.diameter, 40.0);
  EXPECT_EQ(c.scene.explosion_energy, 5e9);
  EXPECT_EQ(c.scene.physics.t_eps, 0.03);
  EXPECT_NEAR(c.scene.physics.t_theta, 4 * M_PI / 180, 1e-15);
  EXPECT_EQ(c.scene.quiet_steps, 300);
  EXPECT_EQ(c.scene.name, "explosion");
}

TEST(Config, ImpactSceneIsABlock) {
  const Config c = load_config(resolve_scene_path("impact"));
  EXPECT_EQ(c.scene.kind, SceneKind::kImpact);
  EXPECT_EQ(c.scene.lattice.shape, SolidShape::kBlock);
  EXPECT_EQ(c.scene.lattice.width, 40.0);
  EXPECT_EQ(c.scene.lattice.height, 20.0);
  EXPECT_EQ(c.scene.impact_speed, 4e4);
  // An empty file with only the kind gets the kind's default shape.
  EXPECT_EQ(parse_config("[scene]\nkind = \"impact\"\n", "x.toml").scene.lattice.shape, SolidShape::kBlock);
}

TEST(Config, OverridesApplyInOrder) {
  const Config c = parse_config("[material]\nE = 1e9\n", "t.toml",
                                {"material.E=2e9", "breaking.enabled=false", "breaking.mode=all", "solid.seed=42",
                                 "material.E=3e9", "breaking.t_theta_deg=2"});
  EXPECT_EQ(c.scene.material.E, 3e9);
  EXPECT_FALSE(c.scene.physics.breaking_enabled);
  EXPECT_EQ(c.scene.physics.break_mode, BreakMode::kAll);
  EXPECT_EQ(c.scene.lattice.seed, 42u);
  EXPECT_NEAR(c.scene.physics.t_theta, 2 * M_PI / 180, 1e-15);
}

TEST(Config, UnknownKeyNamesFileLineAndKey) {
  const std::string e = error_of("[material]\ndensity = 5\nYoung = 3\n");
  EXPECT_NE(e.find("test.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("material.Young"), std::string::npos) << e;
}

TEST(Config, WrongTypeNamesKeyAndValue) {
  const std::string e = error_of("[breaking]\nenabled = \"yes\"\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("breaking.enabled"), std::string::npos) << e;
  EXPECT_NE(e.find("\"yes\""), std::string::npos) << e;
}

TEST(Config, ImpossibleValuesAreRejected) {
  for (const char* text : {"[material]\nE = -5e9\n", "[material]\nY = 0\n", "[material]\ndensity = 0.0\n",
                           "[run]\ndt = 0\n", "[run]\ndt = -1e-6\n", "[breaking]\nt_eps = 0\n",
                           "[breaking]\nt_theta_deg = 0\n", "[solid]\ndisorder = 1.5\n", "[solid]\ncell = 100\n",
                           "[run]\nquiet_steps = 0\n", "[scene]\nkind = \"implosion\"\n",
                           "[breaking]\nmode = \"shear\"\n", "[solid]\ndiameter = nan\n"}) {
    const std::string e = error_of(text);
    EXPECT_FALSE(e.empty()) << text;
    EXPECT_NE(e.find("test.toml"), std::string::npos) << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << "one line: " << e;
  }
  EXPECT_NE(error_of("[material]\nE = -5e9\n").find("-5000000000"), std::string::npos);
}

TEST(Config, SyntaxErrorGivesLine) {
  const std::string e = error_of("[material]\nE = 5e9\nY = = 3\n");
  EXPECT_NE(e.find("test.toml:3"), std::string::npos) << e;
  EXPECT_NE(e.find("syntax"), std::string::npos) << e;
}

TEST(Config, BadOverrides) {
  EXPECT_NE(error_of("", {"material.Q=1"}).find("material.Q"), std::string::npos);
  EXPECT_NE(error_of("", {"material.E"}).find("section.key=value"), std::string::npos);
  EXPECT_NE(error_of("", {"material.E=abc"}).find("abc"), std::string::npos);
  EXPECT_NE(error_of("", {"material.E=-1"}).find("--set material.E=-1"), std::string::npos);
  EXPECT_NE(error_of("", {"breaking.enabled=3"}).find("breaking.enabled"), std::string::npos);
}

TEST(Config, BareKeyOutsideSectionIsAnError) {
  EXPECT_NE(error_of("seed = 3\n").find("seed"), std::string::npos);
}

// The resolved config reproduces the definition: same hash after a round trip.
TEST(Config, ResolvedConfigRoundTrips) {
  const Config c = load_config(resolve_scene_path("impact"), {"material.E=1.234567890123e9", "solid.seed=9"});
  const Config again = parse_config(resolved_config_toml(c.scene), "impact.toml");
  EXPECT_EQ(resolved_config_toml(again.scene), resolved_config_toml(c.scene));
  EXPECT_EQ(config_hash(again.scene), config_hash(c.scene));
  EXPECT_NE(config_hash(c.scene), config_hash(load_config(resolve_scene_path("impact")).scene));
}

TEST(Config, MissingFileIsAnError) {
  EXPECT_THROW(load_config("/nonexistent/scene.toml"), ConfigError);
}

}  // namespace
}  // namespace fragsim

namespace fragsim {
namespace {

// Non-ASCII outside comments is refused before the TOML library sees it (toml++ 3.3.0 has
// undefined behaviour on some of it: upstream issue #295, found by tests/fuzz/fuzz_config.cpp
// with the input kept in tests/fuzz/corpus_config/regression_tomlpp_295_nonascii_key).
TEST(Config, NonAsciiOutsideCommentsIsRefused) {
  const std::string e = error_of("[run]\n\xc9\x8b_max = 1\n");
  EXPECT_NE(e.find("test.toml:2"), std::string::npos) << e;
  EXPECT_NE(e.find("non-ASCII"), std::string::npos) << e;
  EXPECT_NE(error_of("", {"breaking.mode=\xc3\xa9"}).find("non-ASCII"), std::string::npos);
  // Comments may hold any text.
  EXPECT_EQ(error_of("# d\xc3\xa9j\xc3\xa0 vu: 40 cm \xe2\x80\x94 the paper's disc\n[solid]\ndiameter = 40 # \xc3\xb8\n"), "");
}

}  // namespace
}  // namespace fragsim
