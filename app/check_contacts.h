// `fragsim check-contacts`: cross-check of our convex-pair contact against Box2D 2.4.1.
#pragma once

#include <cstdint>

namespace fragsim {

struct CheckContactsArgs {
  int pairs = 10000;     // --pairs N random convex pairs
  uint64_t seed = 1;     // --seed S
  bool verbose = false;  // --verbose: print the worst cases in full
};

// Prints a summary; returns 0 when every bound holds, 1 otherwise.
int check_contacts_command(const CheckContactsArgs& args);

}  // namespace fragsim
