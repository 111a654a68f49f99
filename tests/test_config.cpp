// SPDX-License-Identifier: GPL-3.0-or-later
// Config files and overrides (app/config.h): defaults, errors that name file, line, key, value.
#include "app/lib/config.h"

#include <gtest/gtest.h>
#include "app/lib/toml.h"

#include <cmath>
#include <optional>
#include <random>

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
  EXPECT_EQ(c.scene.explosion.energy, 5e9);
  EXPECT_EQ(c.scene.physics.t_eps, 0.03);
  EXPECT_NEAR(c.scene.physics.t_theta, 4 * M_PI / 180, 1e-15);
  EXPECT_EQ(c.run.quiet_time, 3e-4);  // s: the paper's 300 steps of 1e-6 s (docs/model.md#stopping)
  EXPECT_EQ(c.run.quiet_steps, 0);    // unset: run.quiet_time is the rule
  EXPECT_EQ(c.name, "explosion");
}

TEST(Config, ImpactSceneIsABlock) {
  const Config c = load_config(resolve_scene_path("impact"));
  EXPECT_EQ(c.scene.kind, SceneKind::kImpact);
  EXPECT_EQ(c.scene.lattice.shape, SolidShape::kBlock);
  EXPECT_EQ(c.scene.lattice.width, 40.0);
  EXPECT_EQ(c.scene.lattice.height, 20.0);
  EXPECT_EQ(c.scene.impact.speed, 4e4);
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
  for (const char* text :
       {"[material]\nE = -5e9\n", "[material]\nY = 0\n", "[material]\ndensity = 0.0\n", "[run]\ndt = 0\n",
        "[run]\ndt = -1e-6\n", "[breaking]\nt_eps = 0\n", "[breaking]\nt_theta_deg = 0\n", "[solid]\ndisorder = 1.5\n",
        "[solid]\ncell = 100\n", "[run]\nquiet_steps = -1\n", "[run]\nquiet_time = 0.0\n",
        "[scene]\nkind = \"implosion\"\n", "[breaking]\nmode = \"shear\"\n", "[solid]\ndiameter = nan\n"}) {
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

TEST(Config, BareKeyOutsideSectionIsAnError) { EXPECT_NE(error_of("seed = 3\n").find("seed"), std::string::npos); }

// The resolved config reproduces the definition: same hash after a round trip.
TEST(Config, ResolvedConfigRoundTrips) {
  const Config c = load_config(resolve_scene_path("impact"), {"material.E=1.234567890123e9", "solid.seed=9"});
  const Config again = parse_config(resolved_config_toml(c), "impact.toml");
  EXPECT_EQ(resolved_config_toml(again), resolved_config_toml(c));
  EXPECT_EQ(config_hash(again), config_hash(c));
  EXPECT_NE(config_hash(c), config_hash(load_config(resolve_scene_path("impact"))));
}

TEST(Config, MissingFileIsAnError) { EXPECT_THROW(load_config("/nonexistent/scene.toml"), ConfigError); }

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
  EXPECT_EQ(
      error_of("# d\xc3\xa9j\xc3\xa0 vu: 40 cm \xe2\x80\x94 the paper's disc\n[solid]\ndiameter = 40 # \xc3\xb8\n"),
      "");
}

// What the scan lets through: non-ASCII in comments only, and only where a comment is certain.
// The second fuzzer find (tests/fuzz/corpus_config/regression_tomlpp_295_multiline_string_escape)
// opened a multi-line string with four quotes and hid "\<U+FEEF>" behind what a quote-toggling
// scan took for a comment; a generator of TOML fragments then found `a = 1"<U+00B0>"`, which
// toml++ reads as one bare value.
std::string scan_error(const std::string& text) {
  try {
    check_toml_input(text, "scan.toml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, NonAsciiOnlyInCertainComments) {
  const std::string deg = "\xc2\xb0";  // U+00B0, one of the characters toml++ 3.3.0 mishandles
  // Comments after values, after strings holding '#', quotes and escapes, and a byte order mark.
  EXPECT_EQ(scan_error("a = 4 # 4" + deg + "\nb = \"x # \\\" '\" # " + deg + "\nc = 'x#\\' # " + deg + "\n"), "");
  EXPECT_EQ(scan_error("\xef\xbb\xbf# byte order mark " + deg + "\na = 1\n"), "");
  // Strings may not hold it: a quote inside a bare value does not open a string for toml++.
  EXPECT_NE(scan_error("a = \"4" + deg + "\"\n").find("scan.toml:1: non-ASCII character (byte 0xc2) outside a comment"),
            std::string::npos);
  EXPECT_NE(scan_error("a = 1\"" + deg + "\"\n").find("outside a comment"), std::string::npos);
  // A newline ends a one-line string for the scan (toml++ reports the unterminated string).
  EXPECT_NE(scan_error("a = \"x\nb = 1" + deg + "\n").find("scan.toml:2"), std::string::npos);
  EXPECT_EQ(scan_error("a = \"x\nb = 1 # " + deg + "\n"), "");
  // A '#' inside a string is not a comment.
  EXPECT_NE(scan_error("a = \"x # " + deg + "\"\n").find("outside a comment"), std::string::npos);
  // With a multi-line string anywhere, no comment is certain: the CI find, shortened.
  EXPECT_NE(scan_error("a = \"\"\"\"x \"\n# \\" + deg + "\n\"\"\"\n")
                .find("scan.toml:2: non-ASCII character in a file with a multi-line string"),
            std::string::npos);
  EXPECT_NE(scan_error("a = '''x'''\n# " + deg + "\n").find("multi-line"), std::string::npos);
  EXPECT_EQ(scan_error("a = \"\"\"x\"\"\"\n# ASCII comment\n"), "");
}

// Malformed ASCII that breaks toml++ 3.3.0's stated invariants (TOML_ASSERT_ASSUME: an abort
// without NDEBUG, undefined behaviour under clang with it; app/toml.h turns them off) is a
// syntax error naming the file and line, in every build.
TEST(Config, MalformedHeadersAndArraysAreSyntaxErrors) {
  for (const char* text : {"[=]\n", "[\n", "[#\n", "[[[a]]]\n", "[solid]\nx = [}]\n", "[solid]\nx = [1,}]\n"}) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find("test.toml:"), std::string::npos) << text << " -> " << e;
    EXPECT_NE(e.find("TOML syntax error"), std::string::npos) << text << " -> " << e;
  }
  // A backslash does not hide the non-ASCII byte after it.
  EXPECT_NE(scan_error("a = \"\\\xc2\xb0\"\n").find("outside a comment"), std::string::npos);
}

// Fragments of TOML built from the characters that matter here (quotes, backslashes, '#',
// newlines, brackets, and non-ASCII characters toml++ 3.3.0 mishandles or not). For each one the
// scan accepts, turning its non-ASCII bytes into 'x' must not change what toml++ makes of it: the
// same table, or an error on the same line. So what the scan took for comments are comments to
// toml++ (text changed inside a string would change the table). Under the sanitizer build in CI
// the parse of the original also shows that toml++ reached no undefined behaviour. The same
// generator, run for 12 million fragments under clang's UBSan, found the `1"<U+00B0>"` hole in an
// earlier scan within a second, and nothing in the scan below.
TEST(Config, FragmentsTheScanAcceptsReadAsTheirAsciiTwin) {
  const char* atoms[] = {"\"",
                         "'",
                         "\\",
                         "#",
                         "\n",
                         " ",
                         "\t",
                         "\r\n",
                         "a",
                         "=",
                         "1",
                         "[",
                         "]",
                         "{",
                         "}",
                         ",",
                         "\"\"\"",
                         "'''",
                         "a = ",
                         "t",
                         "x.y",
                         "\xc2\xb0",
                         "\xc2\xa0",
                         "\xef\xbb\xaf",
                         "\xe3\x80\x81",
                         "\xe2\x80\x80",
                         "\xef\xbb\xbf"};
  const size_t n_atoms = sizeof(atoms) / sizeof(*atoms);
  std::mt19937_64 rng(20261214);
  int accepted = 0, accepted_non_ascii = 0, mismatches = 0;
  for (int it = 0; it < 200000; ++it) {
    std::string text;
    const int length = 1 + static_cast<int>(rng() % 16);
    for (int i = 0; i < length; ++i) text += atoms[rng() % n_atoms];
    try {
      check_toml_input(text, "fragment.toml");
    } catch (const ConfigError&) {
      continue;
    }
    ++accepted;
    std::string twin = text;
    bool non_ascii = false;
    for (size_t k = 0; k < twin.size(); ++k)
      if (static_cast<unsigned char>(twin[k]) >= 0x80 && !(k < 3 && twin.compare(0, 3, "\xef\xbb\xbf") == 0)) {
        twin[k] = 'x';
        non_ascii = true;
      }
    if (!non_ascii) continue;
    ++accepted_non_ascii;
    auto outcome = [](const std::string& t) -> std::pair<std::optional<toml::table>, int> {
      try {
        return {toml::parse(t), 0};
      } catch (const toml::parse_error& e) {
        return {std::nullopt, static_cast<int>(e.source().begin.line)};
      }
    };
    const auto a = outcome(text), b = outcome(twin);
    const bool same =
        a.first.has_value() == b.first.has_value() && (a.first ? *a.first == *b.first : a.second == b.second);
    if (!same && ++mismatches <= 3)
      ADD_FAILURE() << "scan accepted, toml++ reads it otherwise: " << ::testing::PrintToString(text);
  }
  EXPECT_EQ(mismatches, 0);
  // The generator reaches the interesting cases: 49,839 accepted, 5,031 of them with non-ASCII
  // text, for this seed (measured); the bounds only catch a generator that stopped producing them.
  // Letting strings hold non-ASCII (the first scan's rule) fails this test (tried).
  EXPECT_GT(accepted, 20000);
  EXPECT_GT(accepted_non_ascii, 2000);
}

}  // namespace
}  // namespace fragsim
