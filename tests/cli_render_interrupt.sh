#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# An interrupted render never looks complete (issue #23): SIGINT while the run is set up, while
# the simulation runs, and after the simulation has finished while frames are still drawn. Each
# ends with exit 130; the last two leave summary.json with "complete": false, "stop_reason":
# "interrupted" and "frames_drawn" equal to the PNG files and frames.csv rows kept. (The third
# phase ended with exit 0 and "complete": true over a truncated sequence before.)
# usage: cli_render_interrupt.sh FRAGSIM WORKDIR
source "$(dirname "$0")/cli_common.sh" "$1" "$2"

# interrupt PHASE DIR PID: SIGINT, then exit 130 and (unless set-up) an honest summary.json.
interrupt() {
  local phase=$1 dir=$2 pid=$3
  kill -0 "$pid" 2> /dev/null || { fail "$phase: the render ended before the signal; make it longer"; return; }
  kill -INT "$pid"
  wait "$pid"
  local rc=$?
  [ "$rc" -eq 130 ] || fail "$phase: exit $rc, expected 130"
  [ "$phase" = set-up ] && { [ -e "$dir/summary.json" ] && fail "set-up: a summary.json was written"; return; }
  /usr/bin/python3 - "$dir" "$phase" <<'PY' || failures=$((failures + 1))
import glob, json, sys
d, phase = sys.argv[1:3]
s = json.load(open(d + "/summary.json"))
pngs = len(glob.glob(d + "/frame_*.png"))
rows = sum(1 for _ in open(d + "/frames.csv")) - 1
ok = s["complete"] is False and s["stop_reason"] == "interrupted" and s.get("frames_drawn") == pngs == rows
print("%s: complete %s, stop_reason %s, frames_drawn %s, %d PNG files, %d frames.csv rows" %
      (phase, s["complete"], s["stop_reason"], s.get("frames_drawn"), pngs, rows))
sys.exit(0 if ok else "FAIL: %s: summary.json does not say the render was interrupted" % phase)
PY
}

# 1. While the lattice is being built (a large solid; nothing is drawn yet).
"$fragsim" render explosion --set solid.diameter=1000 --quiet --threads 1 --out setup > /dev/null 2>&1 &
pid=$!
sleep 1
interrupt set-up setup "$pid"

# 2. While the simulation runs (10^4 steps, few frames): after the first frame, before summary.json.
"$fragsim" render explosion --set breaking.enabled=false --set run.t_max=1e-2 --fps 2e3 --quiet --out during > /dev/null 2>&1 &
pid=$!
wait_for during/frame_000000.png || fail "during: no first frame"
[ -e during/summary.json ] && fail "during: the simulation had already finished"
interrupt during-simulation during "$pid"

# 3. After the simulation wrote its summary.json, while frames are still being drawn (a short
# run with many frames).
render=(render explosion --set solid.diameter=20 --set run.t_max=2e-3 --fps 4e4 --quiet)
"$fragsim" "${render[@]}" --out after > /dev/null 2>&1 &
pid=$!
wait_for after/summary.json || fail "after: no summary.json"
interrupt after-simulation after "$pid"

finish cli_render_interrupt "every phase ends with exit 130 and an incomplete summary"
