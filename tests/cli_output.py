# SPDX-License-Identifier: GPL-3.0-or-later
"""What `fragsim run` prints (issue #23): --quiet nothing but errors; --summary and the default
the result lines (fragments, broken beams, beta_mle +- err, K and nu for uniaxial, the stop
reason, where the outputs are), each number the one summary.json holds; the t_max note under the
paper's contact law only; progress off a terminal as a line per tenth of run.t_max, and on a
terminal (a pty) a bar with the broken beams and fragments so far.

Also the counts the docs give: docs/model.md's impact block of N x M cells is the dry run's
polygon count, and README.md's exit codes are main.cpp's (2 bad input, 1 the rest, 130).

Usage: cli_output.py FRAGSIM WORKDIR SOURCE_DIR
"""
import json
import os
import pty
import re
import shutil
import subprocess
import sys

fragsim, work, source = sys.argv[1], sys.argv[2], sys.argv[3]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
failures = []

# A 16 cm disc (~180 polygons): breaks within 0.5 ms; at t_max = 5e-4 s it is still breaking,
# so it ends at run.t_max (1 s of CPU at most).
SMALL = ["--set", "solid.diameter=16", "--set", "run.t_max=5e-4"]


def run(*args, **kw):
    return subprocess.run([fragsim, *args], capture_output=True, text=True, timeout=120, **kw)


def check(ok, what):
    if not ok:
        failures.append(what)


def summary(d):
    with open(os.path.join(d, "summary.json")) as f:
        return json.load(f)


# 1. --quiet: nothing on stdout or stderr for a good run; a bad one still says why (exit 2).
r = run("run", "explosion", *SMALL, "--out", f"{work}/quiet", "--quiet")
check(r.returncode == 0, f"--quiet: exit {r.returncode}")
check(r.stdout == "" and r.stderr == "", f"--quiet printed: {r.stdout!r} {r.stderr!r}")
r = run("run", "explosion", *SMALL, "--set", "breaking.t_eps=3", "--out", f"{work}/quiet_bad", "--quiet")
check(r.returncode == 2 and r.stdout == "" and r.stderr.count("\n") == 1 and "breaking.t_eps" in r.stderr,
      f"--quiet, bad key: exit {r.returncode}, {r.stdout!r} {r.stderr!r}")
r = run("run", "explosion", "--quiet", "--summary")
check(r.returncode == 2, "--quiet --summary together accepted")

# 2. --summary: the result lines, no progress; each number as summary.json has it.
d = f"{work}/summary"
r = run("run", "explosion", *SMALL, "--out", d, "--summary")
check(r.returncode == 0 and r.stderr == "", f"--summary: exit {r.returncode}, stderr {r.stderr!r}")
s = summary(d)
f = s["fragments"]
out = r.stdout
check(f"fragments: {f['count']} ({f['singles']} of one polygon), broken beams: {s['broken_beams']} of {s['beams']}"
      in out, f"--summary: no fragments line matching summary.json:\n{out}")
m = re.search(r"beta_mle = ([0-9.]+) \+- ([0-9.]+)", out)
check(m is not None and f["beta_mle"] is not None, f"--summary: no beta_mle +- err line:\n{out}")
if m and f["beta_mle"] is not None:
    check(abs(float(m.group(1)) - f["beta_mle"]) < 5e-4, f"beta_mle {m.group(1)} vs summary.json {f['beta_mle']}")
    check(abs(float(m.group(2)) - f["beta_mle_err"]) <= 0.01 * f["beta_mle_err"] + 1e-9,
          f"beta_mle_err {m.group(2)} vs summary.json {f['beta_mle_err']}")
m = re.search(r"beta_large = ([0-9.]+)(?: \+- ([0-9.]+))?", out)
if f.get("beta_large") is None:
    check(m is None, f"beta_large printed where summary.json has none:\n{out}")
else:
    check(m is not None and abs(float(m.group(1)) - f["beta_large"]) < 5e-4,
          f"beta_large line vs summary.json {f['beta_large']}:\n{out}")
check("stopped by run.t_max" in out, f"--summary: no stop reason:\n{out}")
check(f"outputs in {d}/" in out, f"--summary: outputs not named:\n{out}")
# Ended at run.t_max under the paper's law: the one line that says what it means, with the link.
check("docs/model.md#contact-law" in out, f"paper law at run.t_max: no note:\n{out}")
r = run("run", "explosion", *SMALL, "--set", "contacts.law=potential", "--out", f"{work}/potential", "--summary")
check(r.returncode == 0 and "docs/model.md#contact-law" not in r.stdout,
      f"potential law: the paper-law note printed:\n{r.stdout}")
r = run("run", "explosion", "--set", "solid.diameter=16", "--set", "run.t_max=5e-3", "--out", f"{work}/quiet_stop",
        "--summary")
check("stop rule" in r.stdout and "docs/model.md#contact-law" not in r.stdout,
      f"a run ended by the stop rule: wrong stop line or note:\n{r.stdout}")

# 3. uniaxial: K and nu, as summary.json has them.
d = f"{work}/uniaxial"
r = run("run", "uniaxial", "--set", "solid.width=10", "--set", "solid.height=10", "--out", d, "--summary")
u = summary(d)["uniaxial"]
m = re.search(r"K = ([0-9.e+]+) dyn/cm\^2.*nu = ([0-9.]+)", r.stdout)
check(m is not None, f"uniaxial: no K and nu line:\n{r.stdout}")
if m:
    check(abs(float(m.group(1)) / u["K_dyn_per_cm2"] - 1) < 1e-3, f"K {m.group(1)} vs {u['K_dyn_per_cm2']}")
    check(abs(float(m.group(2)) - u["nu"]) < 1e-4, f"nu {m.group(2)} vs {u['nu']}")

# 4. The default, output not a terminal: one progress line per tenth of run.t_max (10 for a run
# that reaches it), each with the broken beams and the fragments so far; then the result lines.
r = run("run", "explosion", *SMALL, "--out", f"{work}/lines")
lines = [l for l in r.stderr.splitlines() if l.startswith("progress:")]
check(len(lines) == 10, f"default, not a terminal: {len(lines)} progress lines, not 10:\n{r.stderr}")
check(all(re.search(r"\d+ broken beams, \d+ fragments", l) for l in lines), f"progress lines:\n{r.stderr}")
check(lines and lines[-1].startswith("progress: 100%"), f"last progress line: {lines[-1:]}")
check("fragments: " in r.stdout and "beta_mle" in r.stdout, f"default: no result lines:\n{r.stdout}")

# 5. On a terminal (stderr a pty): the bar, with the broken beams and fragments so far.
master, slave = pty.openpty()
p = subprocess.Popen([fragsim, "run", "explosion", "--set", "solid.diameter=30", "--set", "run.t_max=2e-3", "--out",
                      f"{work}/tty"], stdout=subprocess.DEVNULL, stderr=slave)
os.close(slave)
tty = b""
while True:
    try:
        chunk = os.read(master, 4096)
    except OSError:
        break
    if not chunk:
        break
    tty += chunk
p.wait(timeout=120)
tty = tty.decode(errors="replace")
check(re.search(r"\[#*\s*\]\s+[0-9.]+%.*\d+ broken beams, \d+ fragments", tty) is not None,
      f"terminal: no bar with broken beams and fragments: {tty[-300:]!r}")
check("progress:" not in tty, "terminal: the log lines were printed as well")

# 6. The docs' counts. The impact block, one polygon per cell (sim/lattice.cpp rounds the cell
# per axis): docs/model.md's "N x M cells" against the polygons the dry run builds.
with open(os.path.join(source, "docs/model.md")) as f:
    m = re.search(r"40 x 20 cm at 1.07 cm gives (\d+) x (\d+) cells", f.read())
r = run("run", "impact", "--dry-run", "--out", f"{work}/impact")
built = re.search(r"^(\d+) polygons", r.stdout, re.M)
check(m is not None and built is not None and int(m.group(1)) * int(m.group(2)) == int(built.group(1)),
      f"docs/model.md's impact block {m and m.groups()} vs {built and built.group(1)} polygons built")
# README's exit codes: bad input 2 (a refused key), the rest 1 (an unwritable folder).
with open(os.path.join(source, "README.md")) as f:
    readme = f.read()
check("2 bad input" in readme and "1 anything else" in readme and "130 interrupted" in readme,
      "README.md does not list the exit codes 2, 1 and 130")
r = run("run", "explosion", "--set", "breaking.t_eps=3", "--out", f"{work}/bad")
check(r.returncode == 2, f"a refused key: exit {r.returncode}, README says 2")
r = run("run", "explosion", *SMALL, "--out", "/proc/fragsim-cannot-write", "--quiet")
check(r.returncode == 1, f"an unwritable folder: exit {r.returncode}, README says 1")

if failures:
    print("FAIL:\n  " + "\n  ".join(failures))
    sys.exit(1)
print("cli_output: --quiet, --summary, the result lines, the t_max note, K and nu, progress lines and bar")
