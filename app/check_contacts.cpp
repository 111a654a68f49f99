// Placeholder until the Box2D cross-check lands.
#include "app/check_contacts.h"

#include <cstdio>

namespace fragsim {

int check_contacts_command(const CheckContactsArgs&) {
  std::fprintf(stderr, "error: fragsim check-contacts is not built yet\n");
  return 1;
}

}  // namespace fragsim
