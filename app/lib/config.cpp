// SPDX-License-Identifier: GPL-3.0-or-later
// Sections: value type and key table | parsing a file | overrides | resolved output.
#include "app/lib/config.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <optional>
#include <sstream>
#include <utility>
#include <variant>
#include <vector>

#include "app/lib/assets.h"
#include "app/lib/format.h"
#include "app/lib/toml.h"

namespace fragsim {
namespace {

// ---------------------------------------------------------------- value type and key table

using Value = ConfigValue;  // config.h
enum class Type { kBool, kInt, kNumber, kString };

const char* type_name(Type t) {
  switch (t) {
    case Type::kBool:
      return "bool";
    case Type::kInt:
      return "integer";
    case Type::kNumber:
      return "number";
    case Type::kString:
      return "string";
  }
  return "?";
}

// "an integer", "a number": for messages.
std::string a_type(Type t) { return std::string(t == Type::kInt ? "an " : "a ") + type_name(t); }

// The shortest text that reads back as the same double, as a TOML float.
std::string format_number(double v) {
  std::string text = format_shortest(v);
  // Keep a TOML float a float.
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

std::string one_line(std::string_view text);

std::string format_value(const Value& v) {
  if (auto b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (auto i = std::get_if<int64_t>(&v)) return std::to_string(*i);
  if (auto d = std::get_if<double>(&v)) return format_number(*d);
  return "\"" + one_line(std::get<std::string>(v)) + "\"";
}

struct Key {
  const char* name;
  Type type;
  const char* unit;
  const char* description;
  // Checks and stores the value; returns "" or what is wrong with it ("must be > 0").
  std::function<std::string(Config&, const Value&)> set;
  std::function<Value(const Config&)> get;
  std::string range;  // the values `set` accepts, for `fragsim keys` ("> 0", "(0, 1)", ...)
};

std::string positive(double v) { return v > 0 && std::isfinite(v) ? "" : "must be a finite number > 0"; }
// The speed of light (cm/s): a driven speed above it is a unit mistake, and far above it the state overflows.
std::string below_light(double v) {
  if (!(v > 0 && std::isfinite(v))) return "must be a finite number > 0";
  return v < 3e10 ? "" : "must be below the speed of light, 3e10 cm/s";
}
// The Gear integrator's scaled derivatives hold dt^5, which underflows for steps far below 1e-30 s.
std::string time_step(double v) {
  if (!(v > 0 && std::isfinite(v))) return "must be a finite number > 0";
  return v >= 1e-30 ? "" : "must be >= 1e-30 s (the integrator's scaled derivatives hold dt^5, which underflows)";
}
std::string non_negative(double v) { return v >= 0 && std::isfinite(v) ? "" : "must be a finite number >= 0"; }
// A threshold strain: a fraction, not a percentage (the GUI shows it in %).
std::string fraction(double v) {
  if (v > 0 && v < 1) return "";
  if (v >= 1 && std::isfinite(v)) return "must be a fraction in (0, 1): 0.03 is 3 %";
  return "must be a fraction in (0, 1)";
}

std::string disorder(double v) { return v > 0 && v <= 1 ? std::string() : std::string("must be in (0, 1]"); }

// The range a number check accepts, as `fragsim keys` shows it (every value finite); "" for a
// check not listed here (tests/cli_keys_ranges.py then fails).
std::string range_of(std::string (*check)(double)) {
  if (check == positive) return "> 0";
  if (check == below_light) return "(0, 3e10)";
  if (check == time_step) return ">= 1e-30";
  if (check == non_negative) return ">= 0";
  if (check == fraction) return "(0, 1)";
  if (check == disorder) return "(0, 1]";
  return "";
}

template <typename Field>
Key number_key(const char* name, const char* unit, const char* description, Field field,
               std::string (*check)(double) = positive) {
  return {name,
          Type::kNumber,
          unit,
          description,
          [field, check](Config& d, const Value& v) {
            const double x = std::get<double>(v);
            std::string problem = check(x);
            if (problem.empty()) field(d) = x;
            return problem;
          },
          [field](const Config& d) { return Value(field(const_cast<Config&>(d))); },
          range_of(check)};
}

template <typename Field>
Key bool_key(const char* name, const char* description, Field field) {
  return {name,
          Type::kBool,
          "",
          description,
          [field](Config& d, const Value& v) {
            field(d) = std::get<bool>(v);
            return std::string();
          },
          [field](const Config& d) { return Value(field(const_cast<Config&>(d))); },
          "true or false"};
}

// "\"a\", \"b\" or \"c\"": the choices of an enum key, in their order.
template <typename E>
std::string choice_list(const std::vector<std::pair<const char*, E>>& choices) {
  std::string list;
  for (size_t k = 0; k < choices.size(); ++k)
    list += std::string(k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + "\"" + choices[k].first + "\"";
  return list;
}

// A string key naming one of a fixed set of values: choices are (name, value) pairs, in the order
// the error message lists them.
template <typename Field, typename E>
Key enum_key(const char* name, const char* description, Field field, std::vector<std::pair<const char*, E>> choices) {
  return {name,
          Type::kString,
          "",
          description,
          [field, choices](Config& d, const Value& v) {
            const auto& s = std::get<std::string>(v);
            for (const auto& [text, value] : choices)
              if (s == text) {
                field(d) = value;
                return std::string();
              }
            std::string message = "must be ";
            for (size_t k = 0; k < choices.size(); ++k)
              message += std::string(k == 0                    ? ""
                                     : k + 1 == choices.size() ? " or "
                                                               : ", ") +
                         "\"" + choices[k].first + "\"";
            return message;
          },
          [field, choices](const Config& d) {
            const E current = field(const_cast<Config&>(d));
            for (const auto& [text, value] : choices)
              if (value == current) return Value(std::string(text));
            return Value(std::string(choices.front().first));
          },
          choice_list(choices)};
}

template <typename Field>
Key int_key(const char* name, const char* unit, const char* description, Field field, int64_t minimum) {
  return {name, Type::kInt, unit, description,
          [field, minimum](Config& d, const Value& v) {
            using Stored = std::decay_t<decltype(field(d))>;
            const int64_t x = std::get<int64_t>(v);
            if (x < minimum) return "must be an integer >= " + std::to_string(minimum);
            // Larger than the field holds (it would wrap round to another number).
            if (x > 0 && static_cast<uint64_t>(x) > static_cast<uint64_t>(std::numeric_limits<Stored>::max()))
              return "must be an integer from " + std::to_string(minimum) + " to " +
                     std::to_string(std::numeric_limits<Stored>::max());
            field(d) = static_cast<Stored>(x);
            return std::string();
          },
          [field](const Config& d) { return Value(static_cast<int64_t>(field(const_cast<Config&>(d)))); },
          // A TOML integer is an int64: the largest a file can give.
          "integer " + std::to_string(minimum) + " to " +
              std::to_string(
                  std::min<uint64_t>(std::numeric_limits<std::decay_t<decltype(field(std::declval<Config&>()))>>::max(),
                                     std::numeric_limits<int64_t>::max()))};
}

const std::vector<Key>& keys() {
  static const std::vector<Key> table = {
      enum_key(
          "scene.kind",
          "initial condition: \"explosion\" (disc blown from inside), \"impact\" (block hit from below) or "
          "\"uniaxial\" (block pulled or pushed, elastic moduli) or \"plate\" (disc thrown onto a hard plate)",
          [](Config& c) -> SceneKind& { return c.scene.kind; },
          std::vector<std::pair<const char*, SceneKind>>{{"explosion", SceneKind::kExplosion},
                                                         {"impact", SceneKind::kImpact},
                                                         {"uniaxial", SceneKind::kUniaxial},
                                                         {"plate", SceneKind::kPlate}}),
      enum_key(
          "solid.shape", "\"disc\" (default for explosion) or \"block\" (default for impact and uniaxial)",
          [](Config& c) -> SolidShape& { return c.scene.lattice.shape; },
          std::vector<std::pair<const char*, SolidShape>>{{"disc", SolidShape::kDisc}, {"block", SolidShape::kBlock}}),
      int_key(
          "solid.seed", "", "random seed of the Voronoi lattice",
          [](Config& c) -> uint64_t& { return c.scene.lattice.seed; }, 0),
      number_key("solid.cell", "cm", "side of the lattice grid cell (one polygon per cell)",
                 [](Config& c) -> double& { return c.scene.lattice.cell; }),
      number_key(
          "solid.disorder", "", "seed disorder a in (0, 1]: seeds uniform in a centred square of side a*cell",
          [](Config& c) -> double& { return c.scene.lattice.disorder; }, disorder),
      number_key("solid.diameter", "cm", "disc diameter",
                 [](Config& c) -> double& { return c.scene.lattice.diameter; }),
      number_key("solid.width", "cm", "block width (x)", [](Config& c) -> double& { return c.scene.lattice.width; }),
      number_key("solid.height", "cm", "block height (y)", [](Config& c) -> double& { return c.scene.lattice.height; }),
      number_key("material.density", "g/cm^3", "polygon density rho",
                 [](Config& c) -> double& { return c.scene.material.density; }),
      number_key("material.E", "dyn/cm^2", "beam Young modulus E (G = E/2)",
                 [](Config& c) -> double& { return c.scene.material.E; }),
      number_key("material.Y", "dyn/cm^2", "grain bulk Young modulus Y of the overlap repulsion",
                 [](Config& c) -> double& { return c.scene.material.Y; }),
      bool_key("beams.enabled", "elastic beams between neighbouring polygons",
               [](Config& c) -> bool& { return c.scene.physics.beams_enabled; }),
      bool_key("contacts.enabled", "overlap repulsion between polygons",
               [](Config& c) -> bool& { return c.scene.physics.contacts_enabled; }),
      enum_key(
          "contacts.law",
          "\"paper\" (F = Y A / L_c, not conservative) or \"potential\" (gradient of Y A^2 / (2 L_c h), conserves "
          "energy)",
          [](Config& c) -> ContactLaw& { return c.scene.physics.contact_law; },
          std::vector<std::pair<const char*, ContactLaw>>{{"paper", ContactLaw::kPaper},
                                                          {"potential", ContactLaw::kPotential}}),
      bool_key("breaking.enabled", "beams break by the von Mises-like rule",
               [](Config& c) -> bool& { return c.scene.physics.breaking_enabled; }),
      enum_key(
          "breaking.mode", "\"stretch\" (only beams with eps > 0 break) or \"all\"",
          [](Config& c) -> BreakMode& { return c.scene.physics.break_mode; },
          std::vector<std::pair<const char*, BreakMode>>{{"stretch", BreakMode::kStretch}, {"all", BreakMode::kAll}}),
      number_key(
          "breaking.t_eps", "", "stretching threshold t_eps (fraction: 0.03 is 3 %)",
          [](Config& c) -> double& { return c.scene.physics.t_eps; }, fraction),
      {"breaking.t_theta_deg", Type::kNumber, "deg", "bending threshold t_theta",
       [](Config& d, const Value& v) {
         const double x = std::get<double>(v);
         std::string problem = positive(x);
         if (problem.empty()) d.scene.physics.t_theta = x * M_PI / 180.0;
         return problem;
       },
       [](const Config& d) { return Value(d.scene.physics.t_theta * 180.0 / M_PI); }, range_of(positive)},
      bool_key("damping.enabled", "velocity-dependent damping (quasi-static runs); off in the paper's runs",
               [](Config& c) -> bool& { return c.scene.physics.damping_enabled; }),
      number_key(
          "damping.contact_ratio", "", "overlap damping as a fraction of critical",
          [](Config& c) -> double& { return c.scene.physics.contact_damping_ratio; }, non_negative),
      number_key(
          "damping.beam_ratio", "", "beam stretch damping as a fraction of critical",
          [](Config& c) -> double& { return c.scene.physics.beam_damping_ratio; }, non_negative),
      number_key("explosion.energy", "erg", "explosion energy E0 given to the explosive's neighbours",
                 [](Config& c) -> double& { return c.scene.explosion.energy; }),
      number_key("impact.speed", "cm/s", "speed of the projectile polygon (4e4 cm/s = 400 m/s)",
                 [](Config& c) -> double& { return c.scene.impact.speed; }),
      number_key(
          "plate.speed", "cm/s", "speed of the whole solid towards the plate (1e4 cm/s = 100 m/s)",
          [](Config& c) -> double& { return c.scene.plate.speed; }, below_light),
      {"plate.angle_deg", Type::kNumber, "deg", "angle of the velocity from the plate's normal, in [0, 90)",
       [](Config& d, const Value& v) {
         const double x = std::get<double>(v);
         if (!(x >= 0 && x < 90)) return std::string("must be a number in [0, 90)");
         d.scene.plate.angle = x * M_PI / 180.0;
         return std::string();
       },
       [](const Config& d) { return Value(d.scene.plate.angle * 180.0 / M_PI); }, "[0, 90)"},
      enum_key(
          "uniaxial.mode", "\"elongation\" (layers pulled apart) or \"compression\" (pushed together)",
          [](Config& c) -> bool& { return c.scene.uniaxial.compression; },
          std::vector<std::pair<const char*, bool>>{{"elongation", false}, {"compression", true}}),
      number_key(
          "uniaxial.speed", "cm/s", "final speed of each driven boundary layer",
          [](Config& c) -> double& { return c.scene.uniaxial.speed; }, below_light),
      number_key(
          "uniaxial.ramp_time", "s", "time over which the layers accelerate from rest",
          [](Config& c) -> double& { return c.scene.uniaxial.ramp_time; }, non_negative),
      number_key("uniaxial.layer", "cm", "thickness of each driven boundary layer (top and bottom)",
                 [](Config& c) -> double& { return c.scene.uniaxial.layer; }),
      number_key(
          "run.dt", "s", "time step", [](Config& c) -> double& { return c.scene.physics.dt; }, time_step),
      number_key("run.t_max", "s", "safety stop: the run ends at this time at the latest",
                 [](Config& c) -> double& { return c.run.t_max; }),
      number_key("run.quiet_time", "s",
                 "stop rule: end once no beam has broken for this long, after the first break (breaking on)",
                 [](Config& c) -> double& { return c.run.quiet_time; }),
      int_key(
          "run.quiet_steps", "steps",
          "stop rule in steps instead of run.quiet_time, when > 0: this many successive steps without a break (0: "
          "unset)",
          [](Config& c) -> int& { return c.run.quiet_steps; }, 0),
      int_key(
          "run.series_every", "steps", "steps between rows of series.csv",
          [](Config& c) -> int& { return c.run.series_every; }, 1),
  };
  return table;
}

const Key* find_key(const std::string& name) {
  for (const Key& k : keys())
    if (name == k.name) return &k;
  return nullptr;
}

Config defaults_for(SceneKind kind) {
  Config d;
  d.scene.kind = kind;
  if (kind == SceneKind::kImpact) {
    d.name = "impact";
    d.scene.lattice.shape = SolidShape::kBlock;
  }
  if (kind == SceneKind::kPlate) d.name = "plate";
  if (kind == SceneKind::kUniaxial) {
    d.name = "uniaxial";
    d.scene.lattice.shape = SolidShape::kBlock;
  }
  return d;
}

// Converts a TOML node to the key's type; nullopt when the type is wrong.
std::optional<Value> to_value(const toml::node& node, Type type) {
  switch (type) {
    case Type::kBool:
      if (auto v = node.as_boolean()) return Value(v->get());
      break;
    case Type::kInt:
      if (auto v = node.as_integer()) return Value(static_cast<int64_t>(v->get()));
      break;
    case Type::kNumber:
      if (auto v = node.as_floating_point()) return Value(v->get());
      if (auto v = node.as_integer()) return Value(static_cast<double>(v->get()));
      break;
    case Type::kString:
      if (auto v = node.as_string()) return Value(v->get());
      break;
  }
  return std::nullopt;
}

std::string node_text(const toml::node& node) {
  std::ostringstream s;
  if (node.is_string())
    s << '"' << one_line(node.as_string()->get()) << '"';
  else if (node.is_table())
    s << "(a table)";
  else if (node.is_array())
    s << "(an array)";
  else
    node.visit([&s](auto&& n) { s << n; });
  return s.str();
}

// Control characters (a newline quoted back from the input) escaped: messages stay one line.
std::string one_line(std::string_view text) {
  std::string out;
  for (const char c : text) {
    if (c == '\n')
      out += "\\n";
    else if (c == '\r')
      out += "\\r";
    else if (c == '\t')
      out += "\\t";
    else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
      out += '?';
    else
      out += c;
  }
  return out;
}

// A value quoted back in a message: one line, and long ones cut to their start and their length.
std::string clipped(std::string_view text) {
  const std::string line = one_line(text);
  if (line.size() <= 80) return line;
  return line.substr(0, 60) + "... (" + std::to_string(text.size()) + " characters)";
}

std::string where(const std::string& source, const toml::source_region& region) {
  std::string w = source;
  if (region.begin.line > 0) w += ":" + std::to_string(region.begin.line);
  return w;
}

// Checks that hold across keys; throws ConfigError naming `source`.
void validate(const Config& config, const std::string& source) {
  const SceneDef& d = config.scene;
  auto fail = [&source](const std::string& what) { throw ConfigError(source + ": " + what); };
  const double extent_x = d.lattice.shape == SolidShape::kDisc ? d.lattice.diameter : d.lattice.width;
  const double extent_y = d.lattice.shape == SolidShape::kDisc ? d.lattice.diameter : d.lattice.height;
  if (extent_x < 2 * d.lattice.cell || extent_y < 2 * d.lattice.cell)
    fail("solid.cell = " + format_number(d.lattice.cell) + " cm is too large for the solid (" +
         format_number(extent_x) + " x " + format_number(extent_y) + " cm): it would hold no more than a few polygons");
  const double cells = (extent_x / d.lattice.cell) * (extent_y / d.lattice.cell);
  if (cells > 5e7)
    fail("solid.cell = " + format_number(d.lattice.cell) + " cm gives about " + format_number(cells) +
         " polygons; the limit is 5e7");
  if (config.run.t_max < d.physics.dt)
    fail("run.t_max = " + format_number(config.run.t_max) +
         " s is shorter than run.dt = " + format_number(d.physics.dt) + " s");
  // The step count is an int64 (and a run of 1e15 steps would take years).
  if (config.run.t_max / d.physics.dt > 1e15)
    fail("run.t_max = " + format_number(config.run.t_max) +
         " s is more than 1e15 steps of run.dt = " + format_number(d.physics.dt) + " s");
  if (d.kind == SceneKind::kUniaxial && d.lattice.shape != SolidShape::kBlock)
    fail("scene.kind = \"uniaxial\" needs solid.shape = \"block\"");
  if (d.kind == SceneKind::kUniaxial && 2 * d.uniaxial.layer >= d.lattice.height)
    fail("uniaxial.layer = " + format_number(d.uniaxial.layer) +
         " cm leaves nothing between the driven layers (solid.height = " + format_number(d.lattice.height) + " cm)");
  if (!d.physics.beams_enabled && !d.physics.contacts_enabled)
    fail("beams.enabled and contacts.enabled are both false: the polygons would not interact");
}

// ---------------------------------------------------------------- parsing a file

void apply(Config& d, const Key& key, const Value& v, const std::string& at) {
  const std::string problem = key.set(d, v);
  if (!problem.empty())
    throw ConfigError(at + ": " + key.name + " = " + clipped(format_value(v)) + " " + problem +
                      (key.unit[0] ? std::string(" (") + key.unit + ")" : std::string()));
}

Config build(const toml::table& table, const std::string& source, const std::vector<std::string>& overrides);

Config parse_table_text(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  check_toml_input(text, source);
  toml::table table;
  try {
    table = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ConfigError(where(source, e.source()) + ": TOML syntax error: " + one_line(e.description()));
  }
  return build(table, source, overrides);
}

// Splits "section.key=value"; the value is parsed as a TOML value, or taken as a bare string.
std::pair<const Key*, Value> parse_override(const std::string& text) {
  const std::string at = "--set " + clipped(text);
  const size_t eq = text.find('=');
  if (eq == std::string::npos) throw ConfigError(at + ": expected section.key=value");
  const std::string name = text.substr(0, eq);
  const std::string raw = text.substr(eq + 1);
  const Key* key = find_key(name);
  if (!key) throw ConfigError(at + ": unknown key '" + clipped(name) + "' (`fragsim keys` lists them)");
  std::optional<Value> value;
  const std::string text_parsed = "v = " + raw;
  check_toml_input(text_parsed, at);
  try {
    const toml::table t = toml::parse(text_parsed);
    if (const toml::node* node = t.get("v")) value = to_value(*node, key->type);
  } catch (const toml::parse_error&) {
    if (key->type == Type::kString) value = Value(raw);
  }
  if (!value && key->type == Type::kString) value = Value(raw);
  if (!value) throw ConfigError(at + ": " + name + " needs " + a_type(key->type) + ", got '" + clipped(raw) + "'");
  return {key, *value};
}

Config build(const toml::table& table, const std::string& source, const std::vector<std::string>& overrides) {
  // scene.kind decides the defaults (the shape), so it is read first; an override wins.
  SceneKind kind = SceneKind::kExplosion;
  std::vector<std::pair<const Key*, Value>> parsed_overrides;
  for (const std::string& o : overrides) parsed_overrides.push_back(parse_override(o));
  {
    Config probe;
    if (const toml::node* node = table.at_path("scene.kind").node()) {
      if (auto v = to_value(*node, Type::kString)) {
        apply(probe, *find_key("scene.kind"), *v, where(source, node->source()));
        kind = probe.scene.kind;
      }
    }
    for (const auto& [key, v] : parsed_overrides)
      if (std::string(key->name) == "scene.kind") {
        apply(probe, *key, v, "--set scene.kind");
        kind = probe.scene.kind;
      }
  }
  Config config = defaults_for(kind);
  config.source = source;

  for (const auto& [section_key, section_node] : table) {
    const std::string section = one_line(section_key.str());
    const auto* section_table = section_node.as_table();
    if (!section_table)
      throw ConfigError(where(source, section_key.source()) + ": '" + section +
                        "' must be a [section]; keys are written section.key (`fragsim keys` lists them)");
    for (const auto& [k, node] : *section_table) {
      const std::string name = one_line(section + "." + std::string(k.str()));
      const std::string at = where(source, k.source());
      const Key* key = find_key(name);
      if (!key) throw ConfigError(at + ": unknown key '" + clipped(name) + "' (`fragsim keys` lists them)");
      const auto value = to_value(node, key->type);
      if (!value)
        throw ConfigError(at + ": " + name + " = " + clipped(node_text(node)) + " must be " + a_type(key->type));
      apply(config, *key, *value, at);
    }
  }
  for (size_t k = 0; k < parsed_overrides.size(); ++k)
    apply(config, *parsed_overrides[k].first, parsed_overrides[k].second, "--set " + clipped(overrides[k]));
  // Checks across keys (and later ones: the time step's stability, a blow-up) name the file and
  // the overrides, since a value at fault may have come from either.
  for (const std::string& o : overrides) config.source += " --set " + clipped(o);
  validate(config, config.source);
  // The scene's name is the file's stem.
  std::string stem = source;
  if (const size_t slash = stem.find_last_of('/'); slash != std::string::npos) stem = stem.substr(slash + 1);
  if (const size_t dot = stem.rfind(".toml"); dot != std::string::npos && dot + 5 == stem.size())
    stem = stem.substr(0, dot);
  if (!stem.empty()) config.name = stem;
  return config;
}

}  // namespace

// ---------------------------------------------------------------- public entry points

void check_toml_input(const std::string& text, const std::string& source) {
  // toml++ 3.3.0 (Debian 12) reaches __builtin_unreachable when it asks whether some non-ASCII
  // characters are whitespace (upstream tomlplusplus issue #295, found here twice by
  // tests/fuzz/fuzz_config.cpp). It asks of characters outside strings and comments, of those it
  // reads inside a malformed bare value (1"x), after a backslash in a multi-line string and after
  // a line-ending backslash there. So only comments may hold non-ASCII text, and a comment is
  // recognised only where that is certain:
  // - without three quotes in a row anywhere, toml++ never opens a multi-line string, so every
  //   line starts outside any string;
  // - a '#' outside one-line strings, tracked by toggling at each quote (with \" and \\ escapes),
  //   starts a comment. Where toml++ does not open a string at a quote (one inside a bare token),
  //   it stops with an error at that token's end, before the next space, ',', ']', '}' or '#';
  //   up to there the scan is inside its string, where non-ASCII is refused too.
  // Every key and value fragsim reads is ASCII.
  size_t k = 0;
  if (text.compare(0, 3, "\xef\xbb\xbf") == 0) k = 3;  // toml++'s reader skips a UTF-8 byte order mark
  const bool multi_line_strings = text.find("\"\"\"") != std::string::npos || text.find("'''") != std::string::npos;
  int line = 1;
  char quote = 0;  // the quote of the one-line string the scan is in, or 0
  bool in_comment = false;
  for (; k < text.size(); ++k) {
    const unsigned char c = static_cast<unsigned char>(text[k]);
    if (c == '\n') {
      ++line;
      quote = 0;
      in_comment = false;
    } else if (in_comment) {
      if (c >= 0x80 && multi_line_strings)
        throw ConfigError(source + ":" + std::to_string(line) +
                          ": non-ASCII character in a file with a multi-line string (\"\"\" or '''); "
                          "such a file must be ASCII throughout, comments included");
    } else if (c >= 0x80) {
      throw ConfigError(source + ":" + std::to_string(line) + ": non-ASCII character (byte 0x" +
                        "0123456789abcdef"[c >> 4] + "0123456789abcdef"[c & 15] +
                        ") outside a comment; keys and values must be ASCII (comments may hold any text)");
    } else if (quote) {
      if (c == static_cast<unsigned char>(quote))
        quote = 0;
      else if (c == '\\' && quote == '"' && k + 1 < text.size() && text[k + 1] != '\n' &&
               static_cast<unsigned char>(text[k + 1]) < 0x80)
        ++k;  // the escaped character (a non-ASCII one is refused on the next pass of the loop)
    } else if (c == '"' || c == '\'') {
      quote = static_cast<char>(c);
    } else if (c == '#') {
      in_comment = true;
    }
  }
}

void check_override(const std::string& text) {
  const auto [key, value] = parse_override(text);
  Config probe;
  apply(probe, *key, value, "--set " + one_line(text));
}

std::string resolve_scene_path(const std::string& name) { return scene_file(name); }

std::string scene_path_or_list(const std::string& name_or_path) {
  const bool is_path = name_or_path.find('/') != std::string::npos || name_or_path.find(".toml") != std::string::npos;
  const std::vector<AssetDir> dirs = asset_dirs();
  if (is_path || !find_asset(AssetKind::kScene, name_or_path, dirs).empty()) return resolve_scene_path(name_or_path);
  std::string names;
  for (const AssetEntry& e : list_assets(AssetKind::kScene, dirs)) names += (names.empty() ? "" : ", ") + e.name;
  if (names.empty()) return resolve_scene_path(name_or_path);  // no scenes anywhere: "cannot open" names the folder
  throw ConfigError("no scene named '" + name_or_path + "'; the scenes are " + names +
                    " (a config file needs a / or .toml in its name)");
}

Config parse_config(const std::string& text, const std::string& source, const std::vector<std::string>& overrides) {
  return parse_table_text(text, source, overrides);
}

Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the config file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return parse_table_text(buffer.str(), path, overrides);
}

std::string resolved_config_toml(const Config& def) {
  std::ostringstream out;
  std::string section;
  for (const Key& key : keys()) {
    const std::string name = key.name;
    const std::string s = name.substr(0, name.find('.'));
    if (s != section) {
      out << (section.empty() ? "" : "\n") << "[" << s << "]\n";
      section = s;
    }
    out << name.substr(name.find('.') + 1) << " = " << format_value(key.get(def)) << "\n";
  }
  return out.str();
}

ConfigValue config_value(const Config& config, const std::string& key) {
  const Key* k = find_key(key);
  if (!k) throw ConfigError("unknown key '" + one_line(key) + "' (`fragsim keys` lists them)");
  return k->get(config);
}

std::string config_hash(const Config& def) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : resolved_config_toml(def)) {
    h ^= c;
    h *= 1099511628211ull;
  }
  std::ostringstream s;
  s << std::hex << std::setw(16) << std::setfill('0') << h;
  return s.str();
}

std::vector<KeyDoc> config_keys() {
  const Config d = defaults_for(SceneKind::kExplosion);
  std::vector<KeyDoc> docs;
  for (const Key& k : keys())
    docs.push_back({k.name, type_name(k.type), k.unit, format_value(k.get(d)), k.range, k.description});
  return docs;
}

}  // namespace fragsim
