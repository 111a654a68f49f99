#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the stepping benchmark of an earlier commit, to run beside today's in the same rounds:
#
#   tests/bench/baseline.sh REV [DIR]      # prints the path of REV's fragsim_bench
#   ./build/tests/bench/fragsim_bench --rounds 3 --baseline "$(tests/bench/baseline.sh REV)"
#
# REV's tree is exported (git archive) into DIR/src and built in DIR/build as a Release build
# with CMake's defaults otherwise (the same flags as a default build of today's tree: pass no
# other flags to that one either, or the comparison is of flags too). DIR defaults to
# out/bench-baseline-REV; DIR/src/.fragsim-commit holds REV's full hash, and a second call for
# the same commit reuses the build, while a DIR holding another commit is refused. Everything it
# prints but the path goes to stderr; on failure it prints no path and exits non-zero (and
# fragsim_bench refuses the empty --baseline that gives).
set -eu
if [ $# -lt 1 ] || [ $# -gt 2 ]; then
  echo "usage: tests/bench/baseline.sh REV [DIR]" >&2
  exit 2
fi
root=$(git -C "$(dirname "$0")" rev-parse --show-toplevel)
full=$(git -C "$root" rev-parse --verify --quiet "$1^{commit}") || {
  echo "tests/bench/baseline.sh: $1 is no commit of $root" >&2
  exit 2
}
short=$(git -C "$root" rev-parse --short "$full")
dir=${2:-$root/out/bench-baseline-$short}
stamp="$dir/src/.fragsim-commit"
if [ -f "$stamp" ]; then
  if [ "$(cat "$stamp")" != "$full" ]; then
    echo "tests/bench/baseline.sh: $dir holds commit $(cat "$stamp"), not $full: give another DIR" >&2
    exit 2
  fi
else
  if [ -e "$dir/src" ]; then
    echo "tests/bench/baseline.sh: $dir/src exists but has no $stamp (an interrupted export?): remove it" >&2
    exit 2
  fi
  mkdir -p "$dir"
  rm -rf "$dir/src.tmp"
  mkdir "$dir/src.tmp"
  git -C "$root" archive "$full" | tar -x -C "$dir/src.tmp"
  echo "$full" > "$dir/src.tmp/.fragsim-commit"
  mv "$dir/src.tmp" "$dir/src"
fi
cmake -S "$dir/src" -B "$dir/build" -G Ninja -DCMAKE_BUILD_TYPE=Release >&2
cmake --build "$dir/build" --target fragsim_bench >&2
echo "$dir/build/tests/bench/fragsim_bench"
