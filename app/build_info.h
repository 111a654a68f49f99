// Which code this build was made from, for the outputs that say so (summary.json, sweep and
// reproduction reports, --version).
#pragma once

#include <string>

namespace fragsim {

// The source tree's git commit at build time (12 hex digits), "-dirty" appended when tracked
// files differed from it, or "unknown" when the tree was not a git checkout.
const char* build_commit();

// "fragsim 0.1.0, commit 0123456789ab": the version and the commit.
inline std::string build_identity() {
  return std::string("fragsim ") + FRAGSIM_VERSION + ", commit " + build_commit();
}

}  // namespace fragsim
