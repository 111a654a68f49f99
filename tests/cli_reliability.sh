#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Reliability of the set-up path (issue #23): values the config check accepts but whose derived
# quantities overflow or underflow, a solid too big for the machine, signals while the lattice is
# being built, unit mistakes and impossible options. Each case failed before its fix (a crash
# with exit 139, a false blow-up, 21 GB resident with no word, a SIGTERM ignored for 20 s, a
# 300 % threshold accepted, options accepted that write nothing).
# usage: cli_reliability.sh FRAGSIM WORKDIR
source "$(dirname "$0")/cli_common.sh" "$1" "$2"

# expect_refusal NAME EXIT PATTERN ARGS...: exit code EXIT, one line on stderr matching PATTERN.
expect_refusal() {
  local name=$1 code=$2 pattern=$3
  shift 3
  timeout 60 "$fragsim" "$@" > out.txt 2> err.txt
  local rc=$?
  [ "$rc" -eq "$code" ] || fail "$name: exit $rc, expected $code: $(head -c 300 err.txt)"
  [ "$(grep -c . err.txt)" -eq 1 ] || fail "$name: expected one line on stderr, got: $(cat err.txt)"
  grep -q -- "$pattern" err.txt || fail "$name: stderr does not match '$pattern': $(cat err.txt)"
}

small=(--set solid.diameter=12 --set run.t_max=1e-4 --quiet)
# Values whose masses, stiffnesses or speeds overflow (all crashed in the broad phase, exit 139).
expect_refusal density 2 "material.density = 1e+308 g/cm^3 gives polygon masses" run explosion "${small[@]}" --set material.density=1e308 --out a
expect_refusal modulus 2 "material.E = 1e+308 dyn/cm^2 gives beam stiffnesses" run explosion "${small[@]}" --set material.E=1e308 --out a
expect_refusal energy 2 "explosion.energy = 1e+308 erg gives initial speeds" run explosion "${small[@]}" --set explosion.energy=1e308 --out a
expect_refusal grain-modulus 2 "material.Y = 1e+308" run explosion "${small[@]}" --set material.Y=1e308 --out a
expect_refusal subnormal-density 2 "material.density = 4.94066e-324" run explosion "${small[@]}" --set material.density=5e-324 --out a
expect_refusal impact 2 "impact.speed = 1e+308 cm/s" run impact --set solid.width=8 --set solid.height=8 --set run.t_max=1e-4 --quiet --set impact.speed=1e308 --out a
[ -e a ] && fail "a refused run left its folder"

# A tiny energy is a run, not a blow-up (it was stopped as "blew up at step 10").
timeout 60 "$fragsim" run explosion "${small[@]}" --set explosion.energy=1e-300 --out tiny > /dev/null 2> err.txt ||
  fail "explosion.energy = 1e-300: $(cat err.txt)"
grep -q '"complete": true' tiny/summary.json 2>/dev/null || fail "explosion.energy = 1e-300: no complete summary.json"

# A solid too large for the (faked) machine: refused before anything is built, no folder made.
FRAGSIM_MEMORY_AVAILABLE=1e9 expect_refusal memory 2 "about 1.1e+07 polygons, which need about 36.3 GB of memory, more than the 1 GB available: check solid.diameter and solid.cell, or pass --allow-large" run explosion --set solid.diameter=4000 --out big
[ -e big ] && fail "the memory refusal made its folder"
# A sweep: its parallel runs at once (2 x 65 MB for tiny.toml's 395 polygons) against 100 MB;
# one at a time fits. (The estimate was per run before.)
tiny=$tests_dir/sweeps/tiny.toml
FRAGSIM_MEMORY_AVAILABLE=1e8 expect_refusal sweep-memory 2 "tiny.toml: 2 runs at once (--threads 2) need about 131 MB of memory (the largest solid has about 395 polygons, 65.3 MB), more than the 100 MB available: pass a smaller --threads" sweep "$tiny" --threads 2 --out sweep
[ -e sweep ] && fail "the sweep's memory refusal made its folder"
FRAGSIM_MEMORY_AVAILABLE=1e8 timeout 120 "$fragsim" sweep "$tiny" --threads 1 --seeds 1 --quiet --out sweep > /dev/null 2> err.txt ||
  fail "a sweep whose one run at a time fits: $(cat err.txt)"
# --allow-large lets it past the estimate (a dry run then builds; keep that small).
FRAGSIM_MEMORY_AVAILABLE=1e6 timeout 60 "$fragsim" run explosion --set solid.diameter=12 --dry-run --allow-large > out.txt 2> err.txt ||
  fail "--allow-large --dry-run: $(cat err.txt)"
grep -q "polygons, .* beams; run.dt" out.txt || fail "--dry-run did not print the counts: $(cat out.txt)"
[ -e out/explosion ] && fail "--dry-run wrote out/explosion"

# SIGTERM while a large lattice is being built (nothing polled there) ends the process within 1 s.
timeout 120 "$fragsim" run explosion --set solid.diameter=1000 --set run.t_max=1e-5 --quiet --threads 1 --out build > /dev/null 2> err.txt &
pid=$!
sleep 2
signal_within "the lattice build" TERM "$pid"
grep -q "interrupted while the run was being set up" err.txt || fail "SIGTERM during set-up: $(cat err.txt)"
[ -e build/summary.json ] && fail "SIGTERM during set-up left a summary.json"

# Unit mistakes and options that would write nothing.
expect_refusal percent 2 "breaking.t_eps = 3.0 must be a fraction in (0, 1): 0.03 is 3 %" run explosion --set breaking.t_eps=3
expect_refusal threads 2 "--threads: expected 0 (all cores)" run explosion --threads -3
expect_refusal checkpoint-zero 2 "--checkpoint-every: expected a time in seconds > 0" run explosion --checkpoint-every 0
expect_refusal checkpoint-negative 2 "--checkpoint-every: expected a time in seconds > 0" run explosion --checkpoint-every -1
expect_refusal render-threads 2 "--threads: expected 0 (all cores)" render explosion --threads -1
# Found by cli.key_property (each failed before its range): a step whose dt^5 underflows blew up
# at step 1, a step count past int64, a layer speed of 1e300 cm/s blew up, a value of 5000
# characters was quoted back whole, and a run.dt unstable for material.E = 1e300 exited 1.
expect_refusal tiny-dt 2 "run.dt = 1e-300 must be >= 1e-30 s" run explosion --set run.dt=1e-300 --set run.t_max=1e-299
expect_refusal step-count 2 "run.t_max = 1e+300 s is more than 1e15 steps" run explosion --set run.t_max=1e300
expect_refusal light 2 "uniaxial.speed = 1e+300 must be below the speed of light" run uniaxial --set uniaxial.speed=1e300
expect_refusal long-value 2 'solid.shape = "xxxxxxxxxx.*\.\.\. (5002 characters) must be "disc" or "block"' run explosion --set "solid.shape=\"$(printf 'x%.0s' $(seq 5000))\""
expect_refusal stiff-exit 2 "run.dt = 1e-06 s is unstable" run explosion --set solid.diameter=8 --set material.E=1e300
# A scene name that does not exist lists the scenes (it named a path inside the asset folder).
expect_refusal unknown-scene 2 "no scene named 'nosuch'; the scenes are explosion, impact, plate, uniaxial" run nosuch

finish cli_reliability "all cases behave"
