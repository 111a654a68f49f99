// SPDX-License-Identifier: GPL-3.0-or-later
// Scene configs: TOML files (assets/scenes/*.toml) with the paper's parameters as defaults,
// plus "--set section.key=value" overrides. Every key is declared once in config.cpp's table,
// with its unit, default and check; that table also writes the resolved config and docs/config.md
// key list (`fragsim keys`).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "sim/scene.h"

namespace fragsim {

// A config problem: the message names the file (or "--set"), the line when known, the key and
// the value, on one line.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// How a run steps its scene and records it (app/lib/run.h); sim/ never reads these.
struct RunDef {
  double t_max = 0.02;       // s, safety stop
  double quiet_time = 3e-4;  // s: stop after this long without a break (the paper's 300 steps of 1e-6 s)
  int quiet_steps = 0;       // steps: when > 0, stop after this many steps without a break instead (0: unset)
  int series_every = 10;     // steps between rows of series.csv
};

struct Config {
  std::string name = "explosion";  // the scene's name: its file's stem
  SceneDef scene;                  // what sim/ builds and steps
  RunDef run;
  std::string source;  // file the config came from (and the --set overrides)
};

// Resolves a scene name ("explosion") to its file in the asset folders (app/lib/assets.h), or
// returns the path as given.
std::string resolve_scene_path(const std::string& name_or_path);
// resolve_scene_path, but a name that is no shipped scene is refused listing the scenes there are
// (instead of "cannot open" a path inside the asset folder). Throws ConfigError.
std::string scene_path_or_list(const std::string& name_or_path);

// Parses a TOML config file, then applies the overrides ("section.key=value") in order.
Config load_config(const std::string& path, const std::vector<std::string>& overrides = {});
// Checks one override ("section.key=value") on its own: a known key, a value of its type and
// within its range. Checks across keys need the whole config (load_config). Throws ConfigError.
void check_override(const std::string& text);
// Same from a string (tests); `source` names it in errors.
Config parse_config(const std::string& text, const std::string& source, const std::vector<std::string>& overrides = {});

// Rejects input the TOML library cannot be trusted with (non-ASCII outside comments, or anywhere
// in a file with a multi-line string), with a
// ConfigError naming source and line. parse_config, the --set overrides and load_sweep call it.
void check_toml_input(const std::string& text, const std::string& source);

// The resolved value of one key ("run.t_max"), as resolved_config_toml writes it: for programs that
// read a config by key name (the Python module). Throws ConfigError for an unknown key.
using ConfigValue = std::variant<bool, int64_t, double, std::string>;
ConfigValue config_value(const Config& config, const std::string& key);

// Every key with its resolved value, as TOML that load_config accepts and that reproduces the run.
std::string resolved_config_toml(const Config& config);
// 64-bit FNV-1a hash of resolved_config_toml, as 16 hex digits.
std::string config_hash(const Config& config);

struct KeyDoc {
  std::string name, type, unit, default_value;
  std::string range;  // the values the key accepts: "> 0", "(0, 1)", "integer 1 to 2147483647", "true or false"
  std::string description;
};
// Every key with the defaults of the explosion scene (solid.shape's default depends on scene.kind).
std::vector<KeyDoc> config_keys();

}  // namespace fragsim
