#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the stepping benchmark of an earlier commit, to run beside today's in the same rounds:
#
#   tests/bench/baseline.sh REV [DIR]      # prints the path of REV's fragsim_bench
#   ./build/tests/bench/fragsim_bench --rounds 3 --baseline "$(tests/bench/baseline.sh REV)"
#
# REV's tree is exported (git archive) into DIR/src and built in DIR/build (Release, the same
# compiler and flags as the main build); DIR defaults to out/bench-baseline-REV. A second call
# with the same REV reuses the build. Everything it prints but the path goes to stderr.
set -eu
if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: tests/bench/baseline.sh REV [DIR]" >&2
  exit 2
fi
root=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
rev=$(git -C "$root" rev-parse --short "$1^{commit}" 2>/dev/null) || {
  echo "tests/bench/baseline.sh: $1 is no commit of $root" >&2
  exit 2
}
dir=${2:-$root/out/bench-baseline-$rev}
if [ ! -f "$dir/src/CMakeLists.txt" ]; then
  rm -rf "$dir/src"
  mkdir -p "$dir/src"
  git -C "$root" archive "$rev" | tar -x -C "$dir/src"
fi
cmake -S "$dir/src" -B "$dir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
cmake --build "$dir/build" --target fragsim_bench >&2
echo "$dir/build/tests/bench/fragsim_bench"
