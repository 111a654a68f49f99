#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# ParaView output (CTest cli.vtk): `fragsim run` and `render` with --vtk-every write a VTK series
# that VTK's own reader reads back and that agrees with the run's tables (tests/check_vtk.py),
# with and without --vtk-compress; SIGINT keeps the files and a .pvd that lists only complete
# ones; an unwritable DIR/vtk is a one-line error and leaves no summary.json; bad --vtk-every
# values exit 2; a run without --vtk-every removes an earlier series. 175 polygons, seconds.
#   cli_vtk.sh FRAGSIM WORKDIR [render]   (render: also `fragsim render`, which needs OSMesa)
set -euo pipefail
fragsim=$1
work=$2
check="/usr/bin/python3 $(dirname "$0")/check_vtk.py"
rm -rf "$work"
mkdir -p "$work"
# 175 polygons, ~80 fragments at the end; 1500 steps (the stop rule would end it at ~2300).
small=(explosion --set solid.diameter=16 --set explosion.energy=1e9 --set run.t_max=1.5e-3 --quiet)
# (--summary where a line of the result is read: --quiet prints nothing but errors.)

"$fragsim" run "${small[@]/--quiet/--summary}" --vtk-every 100 --out "$work/plain" > "$work/plain.log"
grep -q "VTK: 16 times in $work/plain/fragsim.pvd" "$work/plain.log" ||
  { echo "FAIL: the run did not report its VTK series:"; cat "$work/plain.log"; exit 1; }
$check "$work/plain" --every 100
# Compressed: the same run, the same arrays (a steps count off the interval: the last is extra).
"$fragsim" run "${small[@]}" --set run.t_max=1.234e-3 --vtk-every 100 --vtk-compress --out "$work/zlib" > /dev/null
$check "$work/zlib" --every 100 --compressed
"$fragsim" run "${small[@]}" --set run.t_max=1.234e-3 --vtk-every 100 --out "$work/raw" > /dev/null
/usr/bin/python3 - "$work/raw" "$work/zlib" <<'PY'
import sys, glob, os
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy
import numpy as np
raw, zlib = sys.argv[1:3]
names = sorted(os.path.basename(p) for p in glob.glob(raw + "/vtk/*.vtp"))
assert names == sorted(os.path.basename(p) for p in glob.glob(zlib + "/vtk/*.vtp")), "different files"
for name in names:
    a, b = [], []
    for d, out in ((raw, a), (zlib, b)):
        r = vtkXMLPolyDataReader(); r.SetFileName(d + "/vtk/" + name); r.Update()
        cd = r.GetOutput().GetCellData()
        out += [vtk_to_numpy(r.GetOutput().GetPoints().GetData())]
        out += [vtk_to_numpy(cd.GetArray(k)) for k in range(cd.GetNumberOfArrays())]
    assert len(a) == len(b) and all(np.array_equal(x, y) for x, y in zip(a, b)), name + ": arrays differ"
    assert os.path.getsize(zlib + "/vtk/" + name) < os.path.getsize(raw + "/vtk/" + name), name + ": not smaller"
print("ok:   compressed and raw files hold the same arrays (%d files)" % len(names))
PY

# The encoding's edge cases: no beam left intact (empty arrays), compressed or not; a solid of
# 2475 polygons, whose points span 11 zlib blocks of 32 KiB.
for z in raw zlib; do
  flag=(); [ $z = zlib ] && flag=(--vtk-compress)
  "$fragsim" run explosion --set solid.diameter=16 --set breaking.t_eps=1e-6 --set breaking.mode=all \
    --set run.t_max=1e-3 --quiet --vtk-every 50 "${flag[@]}" --out "$work/empty-$z" > /dev/null
  grep -q '"intact_beams": 0,' "$work/empty-$z/summary.json" || { echo "FAIL: beams left intact in empty-$z"; exit 1; }
  $check "$work/empty-$z" --every 50 ${flag:+--compressed}
done
"$fragsim" run explosion --set solid.diameter=60 --set run.t_max=2e-6 --quiet --vtk-every 1 --vtk-compress \
  --out "$work/large" > /dev/null
$check "$work/large" --every 1 --compressed

# SIGINT: the run stops after its step, writes that state and its outputs ("complete": false).
"$fragsim" run explosion --set solid.diameter=12 --set run.t_max=1 --set run.quiet_steps=100000000 --quiet \
  --vtk-every 10 --out "$work/int" > "$work/int.log" &
pid=$!
for _ in $(seq 1 3000); do [ -f "$work/int/fragsim.pvd" ] && break; sleep 0.01; done
sleep 0.2
kill -INT "$pid"
rc=0
wait "$pid" || rc=$?
[ "$rc" -eq 130 ] || { echo "FAIL: SIGINT gave exit status $rc"; cat "$work/int.log"; exit 1; }
$check "$work/int" --every 10 --interrupted
# SIGKILL while writing: whatever fragsim.pvd lists reads back complete (.tmp files may stay).
"$fragsim" run explosion --set solid.diameter=12 --set run.t_max=1 --set run.quiet_steps=100000000 --quiet \
  --vtk-every 1 --out "$work/kill" > /dev/null &
pid=$!
for _ in $(seq 1 3000); do [ -f "$work/kill/fragsim.pvd" ] && break; sleep 0.01; done
sleep 0.2
kill -9 "$pid"
wait "$pid" 2> /dev/null || true
/usr/bin/python3 - "$work/kill" <<'PY'
import sys, xml.etree.ElementTree as ET
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
log = vtkStringOutputWindow(); vtkOutputWindow.SetInstance(log)
d = sys.argv[1]
files = [e.get("file") for e in ET.parse(d + "/fragsim.pvd").getroot().iter("DataSet")]
for f in files:
    r = vtkXMLPolyDataReader(); r.SetFileName(d + "/" + f); r.Update()
    assert not log.GetOutput() and r.GetOutput().GetNumberOfCells() > 0, f + ": " + log.GetOutput()
print("ok:   killed with SIGKILL: the %d files fragsim.pvd lists read back" % len(files))
PY

# An unwritable DIR/vtk (a file in its place): one line naming it, exit 1, no summary.json (an
# earlier one is removed too).
mkdir -p "$work/blocked"
touch "$work/blocked/vtk" "$work/blocked/summary.json"
rc=0
"$fragsim" run "${small[@]}" --vtk-every 100 --out "$work/blocked" > "$work/blocked.out" 2> "$work/blocked.err" || rc=$?
[ "$rc" -eq 1 ] && [ "$(wc -l < "$work/blocked.err")" -eq 1 ] && grep -q "$work/blocked/vtk" "$work/blocked.err" &&
  [ ! -e "$work/blocked/summary.json" ] && [ ! -s "$work/blocked.out" ] ||
  { echo "FAIL: unwritable DIR/vtk: exit $rc, summary.json $(ls "$work/blocked")"; cat "$work/blocked.err"; exit 1; }
echo "ok:   unwritable DIR/vtk: $(cat "$work/blocked.err")"

# Bad values: exit 2, one line naming the option and the value.
for bad in 0 -3 abc 1.5 99999999999; do
  rc=0
  "$fragsim" run "${small[@]}" --vtk-every "$bad" --out "$work/bad" > /dev/null 2> "$work/bad.err" || rc=$?
  [ "$rc" -eq 2 ] && [ "$(wc -l < "$work/bad.err")" -eq 1 ] && grep -q -- "--vtk-every" "$work/bad.err" &&
    grep -q -- "'$bad'" "$work/bad.err" && [ ! -e "$work/bad" ] ||
    { echo "FAIL: --vtk-every $bad: exit $rc"; cat "$work/bad.err"; exit 1; }
done
echo "ok:   bad --vtk-every values exit 2: $(cat "$work/bad.err")"

# A run without --vtk-every in the folder of one with: the earlier series is gone.
"$fragsim" run "${small[@]}" --out "$work/plain" > /dev/null
[ ! -e "$work/plain/fragsim.pvd" ] && [ ! -e "$work/plain/vtk" ] ||
  { echo "FAIL: an earlier VTK series survived a run without --vtk-every"; exit 1; }
echo "ok:   a run without --vtk-every removes an earlier series"

if [ "${3:-}" = render ]; then
  # Frames every 20 steps and VTK every 50 (the hook runs every 10): each sees its own steps
  # and the final state.
  "$fragsim" render "${small[@]}" --set run.t_max=1.234e-3 --every 20 --size 64x64 --vtk-every 50 --vtk-compress \
    --out "$work/render" > "$work/render.log"
  $check "$work/render" --every 50 --compressed
  frames=$(($(wc -l < "$work/render/frames.csv") - 1))
  [ "$frames" -eq 63 ] || { echo "FAIL: $frames frames, expected 62 + the last"; exit 1; }
  echo "ok:   render: $frames frames beside the VTK series"
fi
