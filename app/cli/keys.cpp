// SPDX-License-Identifier: GPL-3.0-or-later
// `fragsim keys`: every config key with its type, unit, default, valid range and meaning, as Markdown.
#include <cstdio>

#include "app/cli/cli.h"

namespace fragsim::cli {

Command add_keys(CLI::App& app) {
  CLI::App* keys =
      app.add_subcommand("keys", "list every config key with its unit, default and valid range (markdown)");
  return {keys, [] {
            std::printf("| key | type | unit | default | valid range | meaning |\n|---|---|---|---|---|---|\n");
            for (const auto& k : config_keys())
              std::printf("| `%s` | %s | %s | `%s` | %s | %s |\n", k.name.c_str(), k.type.c_str(), k.unit.c_str(),
                          k.default_value.c_str(), k.range.c_str(), k.description.c_str());
            return 0;
          }};
}

}  // namespace fragsim::cli
