# SPDX-License-Identifier: GPL-3.0-or-later
"""fragsim-gui's bad options (issue #23), the table of tests/cli_bad_options.py for the desktop
app: each is refused with exit 2 and one line naming the option, before a window opens (so with
no display at all). The good command line gets past the checks to the display (exit 1, "cannot
open a display"), which shows that the refusals are the checks' and not the missing display's.
Before: --threads -3, --steps-per-frame 0, --max-fps 0, --settle nan, a bad --set ... all went on
to open a window; an unknown scene name said "cannot open" a path inside the source tree.

usage: cli_gui_options.py FRAGSIM_GUI
"""
import os
import subprocess
import sys

gui = sys.argv[1]
env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
CASES = [
    ("--threads", ["--threads", "-3"]),
    ("--threads", ["--threads", "5000"]),
    ("--sim-nice", ["--sim-nice", "-1"]),
    ("--sim-nice", ["--sim-nice", "20"]),
    ("--steps-per-frame", ["--steps-per-frame", "0"]),
    ("--steps-per-frame", ["--steps-per-frame", "-1"]),
    ("--samples", ["--samples", "-1"]),
    ("--samples", ["--samples", "64"]),
    ("--max-fps", ["--max-fps", "0"]),
    ("--max-fps", ["--max-fps", "nan"]),
    ("--max-fps", ["--max-fps", "inf"]),
    ("--settle", ["--settle", "-1"]),
    ("--settle", ["--settle", "nan"]),
    ("--measure-fps", ["--measure-fps", "-1"]),
    ("--timeout", ["--timeout", "-1"]),
    ("--timeout", ["--timeout", "nan"]),
    ("--size", ["--size", "10x10"]),
    ("--size", ["--size", "abc"]),
    ("--mode", ["--mode", "Ratio"]),
    ("--run-steps", ["--run-steps", "-2"]),
    ("--select-polygon", ["--select-polygon", "-5"]),
    ("--select-beam", ["--select-beam", "-5"]),
    ("--out", ["--out", ""]),
    ("--screenshot", ["--screenshot", ""]),
    ("--record", ["--record", ""]),
    ("--threads", ["--threads", "two"]),
    ("breaking.t_eps", ["--set", "breaking.t_eps=3"]),
    ("material.E", ["--set", "material.E=-1"]),
    ("solid.colour", ["--set", "solid.colour=3"]),
    ("nosuch", ["--set", "nosuch"]),
]
failures = []
for name, args in CASES:
    p = subprocess.run([gui, "explosion", *args], capture_output=True, text=True, timeout=60, env=env)
    lines = [l for l in p.stderr.splitlines() if l.strip()]
    if p.returncode != 2 or len(lines) != 1 or name not in lines[0]:
        failures.append("%s: exit %d, stderr %r" % (" ".join(args), p.returncode, p.stderr[:300]))
# A scene name that does not exist: the scenes there are, never a path inside the asset folder.
p = subprocess.run([gui, "nosuchscene"], capture_output=True, text=True, timeout=60, env=env)
if p.returncode != 2 or "no scene named 'nosuchscene'; the scenes are explosion, impact, plate" not in p.stderr or \
        "/" in p.stderr.split("the scenes are")[0]:
    failures.append("an unknown scene: exit %d, %r" % (p.returncode, p.stderr[:300]))
p = subprocess.run([gui, "explosion", "--threads", "2", "--max-fps", "30", "--set", "breaking.t_eps=0.05"],
                   capture_output=True, text=True, timeout=60, env=env)
if p.returncode != 1 or "cannot open a display" not in p.stderr:
    failures.append("the good command line: exit %d, %r (expected the display to be missing)" %
                    (p.returncode, p.stderr[:300]))
for f in failures:
    print("FAIL:", f)
print("%d bad fragsim-gui options tried; %d failed" % (len(CASES), len(failures)))
sys.exit(1 if failures else 0)
