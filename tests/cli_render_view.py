# SPDX-License-Identifier: GPL-3.0-or-later
"""fragsim render's views (issue #23), read back from each frame's view_cm tEXt chunk:
- `--view fit` never zooms back: each frame's region holds the one before (monotone);
- `--view initial`, on an explosion whose fragments fly out of the initial disc, says so in one
  warning, with the first frame where they leave and a view that holds every frame; that view,
  given as --view X0,Y0,X1,Y1, then draws the same run with no warning.
Before: fit zoomed with each frame's extent, and initial lost the fragments without a word.

Usage: cli_render_view.py FRAGSIM WORKDIR
"""
import glob
import os
import re
import shutil
import struct
import subprocess
import sys

fragsim, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []

# A 12 cm disc exploded: its outer fragments leave the initial disc within 1 ms (at ~1e3 cm/s,
# 6 % of 12 cm is 0.7 cm, 0.7 ms); the stop rule held off to run.t_max. 26 frames of 200x200, a few
# seconds with llvmpipe.
RUN = ["render", "explosion", "--set", "solid.diameter=12", "--set", "run.t_max=2.5e-3", "--set", "run.quiet_steps=100000",
       "--every", "100",
       "--size", "200x200", "--quiet"]


def views(d):
    """Each frame's view_cm (x0, y0, x1, y1), in frame order."""
    out = []
    for path in sorted(glob.glob(os.path.join(d, "frame_*.png"))):
        data = open(path, "rb").read()
        at, view = 8, None
        while at < len(data):
            length, kind = struct.unpack(">I4s", data[at:at + 8])
            if kind == b"tEXt":
                key, _, value = data[at + 8:at + 8 + length].partition(b"\0")
                if key == b"view_cm":
                    view = tuple(float(v) for v in value.decode().split(","))
            at += 12 + length
        if view is None:
            failures.append(f"{path}: no view_cm chunk")
            return out
        out.append(view)
    return out


def render(name, *extra):
    r = subprocess.run([fragsim, *RUN, *extra, "--out", f"{work}/{name}"], capture_output=True, text=True, timeout=300)
    if r.returncode != 0:
        failures.append(f"{name}: exit {r.returncode}: {r.stderr}")
    return r


def holds(outer, inner):
    return outer[0] <= inner[0] and outer[1] <= inner[1] and outer[2] >= inner[2] and outer[3] >= inner[3]


# fit: monotone.
render("fit", "--view", "fit")
fit = views(f"{work}/fit")
if len(fit) < 20:
    failures.append(f"fit: {len(fit)} frames")
for k in range(1, len(fit)):
    if not holds(fit[k], fit[k - 1]):
        failures.append(f"fit: frame {k}'s view {fit[k]} does not hold frame {k - 1}'s {fit[k - 1]}")
        break
if fit and not fit[-1][2] - fit[-1][0] > 1.2 * (fit[0][2] - fit[0][0]):
    failures.append(f"fit: the view did not grow with the fragments: {fit[0]} to {fit[-1]}")

# initial: the warning, once, with the first frame and a view that holds them all.
r = render("initial", "--view", "initial")
initial = views(f"{work}/initial")
if initial and len(set(initial)) != 1:
    failures.append("initial: the view changed between frames")
m = re.search(r"warning: --view initial cannot keep every polygon in the frame: from frame (\d+) \(t = \S+ s\) "
              r"polygons leave it; --view fit follows them, or --view (\S+) holds every frame", r.stderr)
if not m or r.stderr.count("\n") != 1:
    failures.append(f"initial: no one-line warning: {r.stderr!r}")
else:
    if not 0 < int(m.group(1)) < len(initial):
        failures.append(f"initial: first frame outside {m.group(1)} of {len(initial)}")
    rect = m.group(2)
    r = render("fixed", "--view", rect)
    if "warning" in r.stderr:
        failures.append(f"--view {rect} (the suggested view): still a warning: {r.stderr!r}")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print(f"cli_render_view: fit monotone over {len(fit)} frames; initial warns and its suggested view holds every frame")
