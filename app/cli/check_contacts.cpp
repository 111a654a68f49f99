// SPDX-License-Identifier: GPL-3.0-or-later
// `fragsim check-contacts`: our overlap contacts against Box2D 2.4.1 (app/crosscheck/).
#include <memory>

#include "app/cli/cli.h"
#include "app/crosscheck/check_contacts.h"

namespace fragsim::cli {

Command add_check_contacts(CLI::App& app) {
  auto args = std::make_shared<CheckContactsArgs>();
  CLI::App* check = app.add_subcommand("check-contacts", "cross-check the overlap contacts against Box2D 2.4.1");
  check->add_option("--pairs", args->pairs, "random convex pairs")->capture_default_str();
  check->add_option("--plate-polygons", args->plate_polygons, "random convex polygons placed on the plate")
      ->capture_default_str();
  check->add_option("--seed", args->seed, "random seed")->capture_default_str();
  check->add_flag("--verbose", args->verbose, "print the worst cases in full");
  return {check, [args] { return check_contacts_command(*args); }};
}

}  // namespace fragsim::cli
