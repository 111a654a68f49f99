#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Reliability issue acceptance: a run killed with SIGKILL and resumed gives final outputs
# bit-identical to an uninterrupted run (summary.json compared without its timing fields);
# SIGTERM ends a run with "complete": false, a non-zero exit and a checkpoint to resume from.
#   cli_resume.sh FRAGSIM WORKDIR
set -euo pipefail
fragsim=$1
work=$2
rm -rf "$work"
mkdir -p "$work"
# Breaking off: the run always goes to t_max (~4000 steps of ~700 polygons, about a second).
args=(run explosion --set solid.diameter=30 --set breaking.enabled=false --set run.t_max=4e-3 --quiet)

compare() {  # compare DIR_A DIR_B
  for f in series.csv breaks.csv fragments.csv histogram.csv broken_fraction.csv beams.csv config.toml; do
    cmp -s "$1/$f" "$2/$f" || { echo "FAIL: $f differs between $1 and $2"; exit 1; }
  done
  python3 - "$1/summary.json" "$2/summary.json" <<'PY'
import json, sys
a, b = (json.load(open(p)) for p in sys.argv[1:3])
for k in ("wall_s", "build_s", "polygon_steps_per_s", "profile_s"):
    a.pop(k, None); b.pop(k, None)
sys.exit(0 if a == b else "FAIL: summary.json differs: %s" % sorted(k for k in a if a.get(k) != b.get(k)))
PY
}

"$fragsim" "${args[@]}" --out "$work/whole" > /dev/null

# SIGKILL as soon as the first checkpoint is on disk, then resume.
"$fragsim" "${args[@]}" --checkpoint-every 5e-4 --out "$work/killed" > /dev/null &
pid=$!
for _ in $(seq 1 2000); do [ -f "$work/killed/checkpoint.bin" ] && break; sleep 0.005; done
kill -9 "$pid" 2> /dev/null || true
wait "$pid" 2> /dev/null || true
[ -f "$work/killed/checkpoint.bin" ] || { echo "FAIL: no checkpoint was written"; exit 1; }
if [ -f "$work/killed/summary.json" ]; then
  echo "FAIL: the run finished before it could be killed; make it longer"; exit 1
fi
"$fragsim" resume "$work/killed" --quiet > /dev/null
compare "$work/whole" "$work/killed"
echo "SIGKILL + resume: outputs identical"

# SIGTERM: incomplete outputs, exit 130, then resume.
"$fragsim" "${args[@]}" --out "$work/term" > "$work/term.log" &
pid=$!
# The output folder is made after the signal handlers are installed: wait for it, then a bit.
for _ in $(seq 1 2000); do [ -d "$work/term" ] && break; sleep 0.005; done
sleep 0.2
kill -TERM "$pid"
set +e
wait "$pid"
rc=$?
set -e
[ "$rc" -ne 0 ] || { echo "FAIL: SIGTERM gave exit code 0"; exit 1; }
python3 -c "import json,sys; s=json.load(open('$work/term/summary.json')); sys.exit(0 if s['complete'] is False and s['stop_reason']=='interrupted' else 'FAIL: summary after SIGTERM: %s' % s['complete'])"
"$fragsim" resume "$work/term" --quiet > /dev/null
compare "$work/whole" "$work/term"
echo "SIGTERM (exit $rc) + resume: outputs identical"

# resume --set run.t_max continues a finished run past its end: the same outputs as one run to
# the later time. Breaking off, so the run ends at t_max (2e-3 s) and then at 4e-3 s.
short=(run explosion --set solid.diameter=30 --set breaking.enabled=false --set run.t_max=2e-3 --quiet)
"$fragsim" "${short[@]}" --checkpoint-every 5e-4 --out "$work/extended" > /dev/null
"$fragsim" resume "$work/extended" --set run.t_max=4e-3 --quiet > /dev/null
compare "$work/whole" "$work/extended"
echo "resume --set run.t_max=4e-3 after a run to 2e-3: outputs identical to a run to 4e-3"

# --set run.quiet_time on a run whose config holds run.quiet_steps > 0 (as every checkpoint made
# before run.quiet_time existed does: quiet_steps = 300) makes the time the rule: quiet_steps,
# which would override it, is cleared, as the resumed run's config.toml shows.
"$fragsim" "${short[@]}" --set run.quiet_steps=300 --checkpoint-every 5e-4 --out "$work/steps" > /dev/null
"$fragsim" resume "$work/steps" --set run.t_max=3e-3 --set run.quiet_time=5e-4 --quiet > /dev/null
grep -q '^quiet_steps = 0$' "$work/steps/config.toml" && grep -q '^quiet_time = 0.0005$' "$work/steps/config.toml" ||
  { echo "FAIL: resume --set run.quiet_time kept run.quiet_steps: $(grep quiet "$work/steps/config.toml")"; exit 1; }
echo "resume --set run.quiet_time clears run.quiet_steps = 300 of an older config"

# A finished run: said so, nothing rewritten (exit 0).
before=$(stat -c %Y.%s "$work/extended/summary.json")
out=$("$fragsim" resume "$work/extended")
echo "$out" | grep -q "the run is complete" || { echo "FAIL: resume of a finished run said: $out"; exit 1; }
[ "$(stat -c %Y.%s "$work/extended/summary.json")" = "$before" ] || { echo "FAIL: resume of a finished run rewrote it"; exit 1; }

# Refusals in one line with exit 2: a key unsafe mid-run, a folder without checkpoint.bin.
expect_refusal() {  # expect_refusal PATTERN ARGS...
  local pattern=$1
  shift
  set +e
  "$fragsim" "$@" > /dev/null 2> "$work/err.txt"
  local rc=$?
  set -e
  [ "$rc" -eq 2 ] && [ "$(grep -c . "$work/err.txt")" -eq 1 ] && grep -q -- "$pattern" "$work/err.txt" ||
    { echo "FAIL: $* gave exit $rc: $(cat "$work/err.txt")"; exit 1; }
}
expect_refusal "a resumed run can change only run.t_max, run.quiet_time and run.quiet_steps" resume "$work/extended" --set material.E=1e9
expect_refusal "a resumed run can change only run.t_max, run.quiet_time and run.quiet_steps" resume "$work/extended" --set run.series_every=5
mkdir -p "$work/nocheckpoint"
expect_refusal "checkpoint.bin does not exist: .*--checkpoint-every" resume "$work/nocheckpoint"
echo "resume refusals: one line, exit 2"
