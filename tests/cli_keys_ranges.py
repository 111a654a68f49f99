# SPDX-License-Identifier: GPL-3.0-or-later
"""Every key's valid range, as `fragsim keys` states it (and docs/config.md, which is the same
table: cli.keys_match_readme), is the range the config check applies (issue #23): every row has
one; for each number, integer, string and bool key, values just outside the stated range are
refused with exit 2 in one line naming the key, and the values at its edges are not refused for
the key's own range (they may still be refused by a check across keys, as their own message
says). Values go through `fragsim run explosion --dry-run` on a small disc: nothing runs.

Usage: cli_keys_ranges.py FRAGSIM WORKDIR
"""
import os
import re
import shutil
import subprocess
import sys

fragsim, work = sys.argv[1], sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []
tried = 0

rows = []
keys = subprocess.run([fragsim, "keys"], capture_output=True, text=True, check=True).stdout
header = keys.splitlines()[0]
if "valid range" not in header:
    sys.exit(f"FAIL: fragsim keys has no valid range column: {header}")
column = [c.strip() for c in header.strip("|").split("|")].index("valid range")
for line in keys.splitlines()[2:]:
    cells = [c.strip() for c in line.strip("|").split("|")]
    rows.append((cells[0].strip("`"), cells[1], cells[column]))


def attempt(key, value):
    """Exit code and stderr of a dry run with key=value."""
    global tried
    tried += 1
    r = subprocess.run([fragsim, "run", "explosion", "--dry-run", "--set", "solid.diameter=8", "--set",
                        f"{key}={value}", "--out", f"{work}/out"], capture_output=True, text=True, timeout=60)
    return r.returncode, r.stderr


def outside(key, value):
    rc, err = attempt(key, value)
    if rc != 2 or err.count("\n") != 1 or key not in err:
        failures.append(f"{key} = {value} is outside its stated range but got exit {rc}: {err.strip()!r}")


def inside(key, value):
    rc, err = attempt(key, value)
    # The key's own check says "KEY = VALUE must ..."; a check across keys says something else.
    if re.search(re.escape(key) + r" = \S+ must", err):
        failures.append(f"{key} = {value} is inside its stated range but refused: {err.strip()!r}")


NUMBER = r"-?[0-9.]+(?:e[-+]?[0-9]+)?"
for key, type_, range_ in rows:
    if not range_:
        failures.append(f"{key}: no valid range in fragsim keys")
        continue
    if type_ == "number":
        if m := re.fullmatch(rf"(>=|>) ({NUMBER})", range_):
            op, low = m.group(1), float(m.group(2))
            below = -1e-300 if low == 0 else low * (1 - 1e-9)
            outside(key, repr(below))
            outside(key, "inf"), outside(key, "nan")
            if op == ">":
                outside(key, repr(low))
                inside(key, "1e-300" if low == 0 else repr(low * (1 + 1e-9)))
            else:
                inside(key, repr(low))
            inside(key, "1e300")
        elif m := re.fullmatch(rf"([\[(])({NUMBER}), ({NUMBER})([\])])", range_):
            low_closed, low, high = m.group(1) == "[", float(m.group(2)), float(m.group(3))
            closed = m.group(4) == "]"
            outside(key, repr(high * (1 + 1e-9))), outside(key, "inf"), outside(key, "nan")
            outside(key, repr(-1e-300 if low == 0 else low * (1 - 1e-9)))
            if low_closed:
                inside(key, repr(low))
            else:
                outside(key, repr(low))
                inside(key, "1e-300" if low == 0 else repr(low * (1 + 1e-9)))
            inside(key, repr(high) if closed else repr(high * (1 - 1e-9)))
            if not closed:
                outside(key, repr(high))
        else:
            failures.append(f"{key}: range {range_!r} is not one this test reads")
    elif type_ == "integer":
        m = re.fullmatch(r"integer (-?\d+) to (\d+)", range_)
        if not m:
            failures.append(f"{key}: range {range_!r} is not one this test reads")
            continue
        low, high = int(m.group(1)), int(m.group(2))
        outside(key, str(low - 1)), outside(key, str(high + 1)), outside(key, "1.5")
        inside(key, str(low)), inside(key, str(high))
    elif type_ == "string":
        choices = re.findall(r'"([^"]*)"', range_)
        if not choices:
            failures.append(f"{key}: range {range_!r} names no choices")
            continue
        for c in choices:
            inside(key, f'"{c}"')
        outside(key, f'"{choices[0].upper()}"'), outside(key, '"nonesuch"'), outside(key, "1")
    elif type_ == "bool":
        if range_ != "true or false":
            failures.append(f"{key}: range {range_!r}")
        inside(key, "true"), inside(key, "false")
        outside(key, '"yes"'), outside(key, "1")
    else:
        failures.append(f"{key}: unknown type {type_}")

if failures:
    print(f"FAIL ({len(failures)} of {tried} inputs):\n  " + "\n  ".join(failures))
    sys.exit(1)
print(f"cli_keys_ranges: {len(rows)} keys, {tried} inputs on both sides of their stated ranges")
