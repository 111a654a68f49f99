#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# MPI issue acceptance: the same sweep run serially and with `mpirun --oversubscribe -np 3`
# gives byte-identical results.csv and report tables; a worker killed mid-sweep loses no
# finished run, the next attempt reports the runs it held, finishes only the missing ones and
# gives the same numbers.
#   cli_mpi.sh FRAGSIM SWEEP WORKDIR
set -euo pipefail
fragsim=$1
sweep=$2
work=$3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
rm -rf "$work"
mkdir -p "$work"
numbers() { grep '^|' "$1/report.md"; cat "$1/results.csv"; }

"$fragsim" sweep "$sweep" --threads 1 --out "$work/serial" --quiet > /dev/null
mpirun --oversubscribe -np 3 "$fragsim" sweep "$sweep" --out "$work/mpi" --quiet > /dev/null
diff <(numbers "$work/serial") <(numbers "$work/mpi") || { echo "FAIL: serial and MPI numbers differ"; exit 1; }
"$fragsim" sweep "$sweep" --threads 2 --out "$work/threads" --quiet > /dev/null
diff <(numbers "$work/serial") <(numbers "$work/threads") || { echo "FAIL: serial and threaded numbers differ"; exit 1; }
echo "serial, 2 threads and 3 MPI ranks: identical numbers"

# Kill worker rank 1 once a first run has finished (rank 1 then holds another one).
mpirun --oversubscribe -np 3 "$fragsim" sweep "$sweep" --out "$work/killed" --quiet > "$work/killed.log" 2>&1 &
launcher=$!
victim=""
for _ in $(seq 1 3000); do
  if [ -f "$work/killed/ledger.csv" ] && grep -q finished "$work/killed/ledger.csv"; then
    for p in $(pgrep -f "fragsim sweep $sweep --out $work/killed" || true); do
      if tr '\0' '\n' < "/proc/$p/environ" 2> /dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1'; then victim=$p; fi
    done
    [ -n "$victim" ] && break
  fi
  sleep 0.01
done
[ -n "$victim" ] || { echo "FAIL: found no worker to kill"; kill "$launcher" 2> /dev/null; exit 1; }
kill -9 "$victim"
set +e
wait "$launcher"
rc=$?
set -e
echo "killed worker $victim; mpirun exit code $rc"
# Complete runs only: mpirun ends the other ranks with SIGTERM, and their runs in flight end
# after their step with a summary.json that says "complete": false.
finished_before=$( (grep -l '"complete": true' "$work"/killed/runs/*/summary.json 2> /dev/null || true) | wc -l)
[ "$finished_before" -ge 1 ] || { echo "FAIL: no finished run was kept"; exit 1; }
[ "$finished_before" -lt 6 ] || { echo "FAIL: every run finished before the kill; make them longer"; exit 1; }
# The next attempt (serial here, any mode works) reports what the killed attempt held.
"$fragsim" sweep "$sweep" --out "$work/killed" --quiet > "$work/rerun.log"
grep -q "Runs lost by an earlier attempt" "$work/killed/report.md" || { echo "FAIL: lost runs not reported"; exit 1; }
grep -q "runs, $(( 6 - finished_before )) to run now" "$work/rerun.log" || { echo "FAIL: rerun did not run only the missing runs: $(cat "$work/rerun.log")"; exit 1; }
diff <(numbers "$work/serial") <(numbers "$work/killed") || { echo "FAIL: numbers after the rerun differ"; exit 1; }
echo "killed worker: $finished_before runs were kept, the rest rerun, identical numbers"
