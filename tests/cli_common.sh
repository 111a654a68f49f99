# SPDX-License-Identifier: GPL-3.0-or-later
# The preamble of the shell tests of the command line (cli_reliability.sh, cli_render_interrupt.sh,
# cli_signals.sh), sourced: `source cli_common.sh FRAGSIM WORKDIR` sets $fragsim, empties WORKDIR
# and enters it, sets $tests_dir (tests/), and gives fail, wait_for, signal_within and finish.
set -u
tests_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)  # tests/, before the cd below
fragsim=$1
work=$2
rm -rf "$work" && mkdir -p "$work" && cd "$work" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# wait_for FILE: up to 60 s.
wait_for() { for _ in $(seq 1 6000); do [ -e "$1" ] && return 0; sleep 0.01; done; return 1; }

# signal_within NAME SIGNAL PID: sends SIGNAL, waits; fails unless the process ends within 1 s
# with exit 130. Sets $rc and $elapsed_ms.
signal_within() {
  local name=$1 sig=$2 pid=$3 start
  kill -0 "$pid" 2> /dev/null || { fail "$name: the process ended before the signal; make it longer"; return; }
  start=$(date +%s%N)
  kill "-$sig" "$pid"
  wait "$pid"
  rc=$?
  elapsed_ms=$((($(date +%s%N) - start) / 1000000))
  [ "$rc" -eq 130 ] || fail "$name: exit $rc after SIG$sig, expected 130"
  [ "$elapsed_ms" -le 1000 ] || fail "$name: SIG$sig took $elapsed_ms ms to end the process"
}

# finish NAME MESSAGE: the summary line and the exit code.
finish() {
  if [ "$failures" -ne 0 ]; then
    echo "$1: $failures failures"
    exit 1
  fi
  echo "$1: $2"
  exit 0
}
