#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Signals while a sweep plans, runs and pools, and while the renderer starts (issue #23): each
# ends the process within 1 s with exit 130 and leaves nothing half-written: no report.md, every
# run's summary.json either complete or saying "complete": false, never a complete render. An
# interrupted sweep says which runs and points it kept, and the same command then finishes it.
# (Before: a sweep installed no handler, so SIGINT killed it with no word of what it kept.)
# usage: cli_signals.sh FRAGSIM WORKDIR
source "$(dirname "$0")/cli_common.sh" "$1" "$2"

# Every summary.json under DIR parses and has "complete"; prints how many are complete.
summaries_whole() {
  /usr/bin/python3 - "$1" << 'PY'
import glob, json, sys
complete = 0
for f in glob.glob(sys.argv[1] + "/runs/*/summary.json"):
    s = json.load(open(f))  # a half-written file fails here
    assert isinstance(s["complete"], bool), f
    complete += s["complete"]
print(complete)
PY
}

# 1. Planning: 3000 points x 8 seeds of config checks (about 20 s here), SIGTERM after 1 s.
/usr/bin/python3 -c '
vals = ", ".join(repr(1e-3 + k * 1e-6) for k in range(3000))
print("[sweep]\ntitle = \"plan\"\nseeds = 8\nset = [\"solid.diameter=12\"]\n[[series]]\nvary = \"run.t_max\"\nvalues = [%s]" % vals)
' > plan.toml
"$fragsim" sweep plan.toml --out plan --quiet > plan.out 2> plan.err &
pid=$!
sleep 1
signal_within "sweep, planning" TERM "$pid"
grep -q "interrupted while the sweep was planning or pooling" plan.err || fail "sweep, planning: $(cat plan.err)"
[ -e plan ] && fail "sweep, planning: made its folder"

# 2. Running: 2 points x 3 seeds of a 24 cm disc, breaking off (each run ~1-3 s); SIGINT once
# the first run is finished. The runs in flight end after their step ("complete": false).
cat > runs.toml << 'EOF_TOML'
[sweep]
title = "runs"
seeds = 3
bootstrap = 20
set = ["solid.diameter=24", "run.t_max=0.006", "breaking.enabled=false"]
[[series]]
vary = "material.E"
values = [4e9, 6e9]
EOF_TOML
"$fragsim" sweep runs.toml --out runs --threads 2 > runs.out 2> runs.err &
pid=$!
for _ in $(seq 1 6000); do grep -q '^  \[1/6\]' runs.err && break; sleep 0.01; done
grep -q '^  \[1/6\] .*, [0-9] of 2 points finished, .* s elapsed, ETA .* s' runs.err ||
  fail "sweep progress: no line with the points finished and an ETA: $(cat runs.err)"
signal_within "sweep, running" INT "$pid"
kept=$(summaries_whole runs) || fail "sweep, running: a summary.json is half-written"
grep -q "sweep runs interrupted: $kept of 6 runs complete .*, [0-9] of 2 points complete.*, in runs/runs/; no report written" runs.out ||
  fail "sweep, running: does not say what it kept ($kept complete): $(cat runs.out)"
[ -e runs/report.md ] && fail "sweep, running: wrote report.md"
"$fragsim" sweep runs.toml --out runs --threads 2 --quiet > again.out 2> again.err || fail "sweep, again: $(cat again.err)"
grep -q "6 runs, $((6 - kept)) to run now" again.out || fail "sweep, again: did not run only the rest: $(cat again.out)"
[ -e runs/report.md ] || fail "sweep, again: no report.md"

# 3. Pooling: the finished runs of a breaking sweep pooled with 1e5 bootstrap resamples (~7 s);
# SIGTERM after 1 s.
sed 's/solid.diameter=24", "run.t_max=0.006", "breaking.enabled=false"/solid.diameter=16", "run.t_max=5e-4"/' runs.toml > pool.toml
"$fragsim" sweep pool.toml --out pool --quiet > /dev/null 2> pool.err || fail "sweep, pool runs: $(cat pool.err)"
rm pool/report.md
sed 's/bootstrap = 20/bootstrap = 100000/' pool.toml > poolbig.toml
"$fragsim" sweep poolbig.toml --out pool --merge --quiet > pool.out 2> pool.err &
pid=$!
sleep 1
signal_within "sweep, pooling" TERM "$pid"
grep -q "interrupted while the sweep was planning or pooling" pool.err || fail "sweep, pooling: $(cat pool.err)"
[ -e pool/report.md ] && fail "sweep, pooling: wrote report.md"
[ "$(summaries_whole pool)" = 6 ] || fail "sweep, pooling: the runs are not all kept complete"

# 4. The renderer starting: SIGTERM a small render at several moments of its first half second
# (the libraries loading, the OSMesa context, the encoder, the lattice, the first frame): it
# ends within 1 s, never with a complete render. (SIGTERM, as a background job of a script
# inherits SIGINT ignored until fragsim installs its handler.) Before the handler is in place,
# SIGTERM's default ends it (exit 143), which is right only if nothing was made yet.
for delay in 0.01 0.03 0.06 0.1 0.2 0.4; do
  "$fragsim" render explosion --set solid.diameter=12 --set run.t_max=2e-2 --quiet --out "render$delay" > /dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  start=$(date +%s%N)
  kill -TERM "$pid"
  wait "$pid"
  rc=$?
  elapsed_ms=$((($(date +%s%N) - start) / 1000000))
  [ "$elapsed_ms" -le 1000 ] || fail "render after $delay s: SIGTERM took $elapsed_ms ms"
  if [ "$rc" -eq 143 ]; then
    [ -e "render$delay" ] && fail "render after $delay s: killed by the default action after it made its folder"
  else
    [ "$rc" -eq 130 ] || fail "render after $delay s: exit $rc after SIGTERM, expected 130"
  fi
  grep -q '"complete": true' "render$delay/summary.json" 2> /dev/null && fail "render after $delay s: a complete summary.json"
done

finish cli_signals "signals while a sweep plans, runs and pools and while the renderer starts end it within 1 s"
