# SPDX-License-Identifier: GPL-3.0-or-later
"""fragsim.run against `fragsim run` on the same config (the same files, byte for byte), a World
stepped by hand to the same end, the power-law fit against summary.json, and Ctrl-C."""
import json
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

import fragsim
from conftest import read_csv

# Fields of summary.json that measure the machine, not the run.
TIMING = ("wall_s", "build_s", "polygon_steps_per_s", "profile_s")


@pytest.fixture(scope="module")
def module_run(small_config, tmp_path_factory):
    out = tmp_path_factory.mktemp("module") / "run"
    summary = fragsim.run(small_config, out, threads=1)
    return out, summary


def test_run_writes_the_cli_files_byte_for_byte(module_run, small_cli_run):
    out, _ = module_run
    for name in ("series.csv", "fragments.csv", "breaks.csv", "beams.csv", "histogram.csv", "broken_fraction.csv",
                 "config.toml"):
        assert (out / name).read_bytes() == (small_cli_run / name).read_bytes(), name
    # A run that fragments: the comparison covers breaks and fragments.
    assert len((out / "breaks.csv").read_text().splitlines()) > 20
    assert len((out / "fragments.csv").read_text().splitlines()) > 5


def test_run_returns_summary_json(module_run, small_cli_run):
    out, summary = module_run
    assert summary == json.loads((out / "summary.json").read_text())
    cli = json.loads((small_cli_run / "summary.json").read_text())
    assert summary["complete"] is True
    for key in set(cli) | set(summary):
        if key not in TIMING:
            assert summary[key] == cli[key], key


def test_world_stepped_by_hand_ends_with_the_cli_fragments(small_config, small_cli_run):
    cli = json.loads((small_cli_run / "summary.json").read_text())
    # By hand, one step at a time until the run's rules say stop; and in part by run().
    by_hand = fragsim.World(small_config)
    while by_hand.stop_reason is None:
        by_hand.step()
    w = fragsim.World(small_config)
    w.step(500)
    w.run()
    for name, a in w.fragments().items():
        assert np.array_equal(a, by_hand.fragments()[name]), name
    assert w.steps == cli["steps"] and w.stop_reason == cli["stop_reason"]
    assert w.time == cli["sim_time_s"]
    frags, table = w.fragments(), read_csv(small_cli_run / "fragments.csv")
    assert list(frags) == list(table)  # fragments.csv's columns, in its order
    for name in table:
        assert np.array_equal(frags[name], table[name]), name  # exact: the CSV has 17 digits
    breaks, logged = w.breaks(), read_csv(small_cli_run / "breaks.csv")
    assert list(breaks) == list(logged)
    for name in logged:
        assert np.array_equal(breaks[name], logged[name]), name
    assert w.intact_beam_count == cli["intact_beams"]


def test_fit_power_law_is_summary_fragments_fit(small_config, tmp_path):
    # A 24 cm disc (~400 polygons) to 3 ms gives enough fragments of 2+ polygons for a valid fit.
    cfg = small_config.with_set({"solid.diameter": 24, "run.t_max": 3e-3})
    summary = fragsim.run(cfg, tmp_path, bootstrap=20)
    block = summary["fragments"]
    table = read_csv(tmp_path / "fragments.csv")
    masses = np.array(table["mass_g"])
    multi = masses[np.array(table["polygons"]) > 1]
    fit = fragsim.fit_power_law(multi, bootstrap=20)
    assert fit["valid"] and block["beta_mle"] is not None
    pairs = {"beta": "beta_mle", "beta_err": "beta_mle_err", "beta_half68": "beta_mle_half68", "xmin": "xmin",
             "ks": "ks_distance", "tail": "tail", "bootstrap": "bootstrap", "candidates": "xmin_candidates",
             "scanned": "xmin_candidates_scanned", "exp_lambda": "exp_lambda_per_g", "llr": "llr_powerlaw_vs_exp",
             "llr_p": "llr_p_value", "llr_full": "llr_full_range", "llr_full_p": "llr_full_range_p_value"}
    for ours, theirs in pairs.items():
        assert fit[ours] == block[theirs], ours
    # The whole block, from a world's fragments.
    w = fragsim.World(cfg)
    w.run()
    f = w.fragments()
    # The order parameters need the beams too (damage), so analyse_fragments, which sees only the
    # masses, leaves them out; they follow from the world's fragments and beams
    # (app/lib/order_parameters.h), to round-off of the sums.
    order = ["largest_fraction", "second_largest_fraction", "mean_mass_ratio", "damage"]
    assert fragsim.analyse_fragments(f["mass_g"], f["polygons"], bootstrap=20) == {
        k: v for k, v in block.items() if k not in order}
    m = np.sort(np.asarray(f["mass_g"]))[::-1]
    total = m.sum()
    assert block["largest_fraction"] == pytest.approx(m[0] / total, rel=1e-12)
    assert block["second_largest_fraction"] == pytest.approx(m[1] / total, rel=1e-12)
    assert block["mean_mass_ratio"] == pytest.approx((m[1:] ** 2).sum() / m[1:].sum() / total, rel=1e-12)
    assert block["damage"] == pytest.approx(1 - w.intact_beam_count / len(w.beam_intact), rel=1e-12)
    # Too few data: not valid, no exception.
    assert fragsim.fit_power_law([1.0, 2.0, 3.0])["valid"] is False


def test_run_refuses_what_the_cli_refuses(small_config, tmp_path):
    with pytest.raises(fragsim.StabilityError, match="unstable"):
        fragsim.run(small_config.with_set({"run.dt": 5e-5}), tmp_path / "unstable")
    assert not (tmp_path / "unstable").exists()  # refused before anything was written


def test_ctrl_c_ends_a_run_as_sigint_ends_the_cli(tmp_path):
    # The run stops after its step, writes its outputs marked incomplete with a checkpoint (as
    # `fragsim run` on SIGINT), and KeyboardInterrupt reaches the script.
    code = ("import fragsim, sys\n"
            "cfg = fragsim.Config.load('explosion', set={'breaking.enabled': False, 'run.t_max': 1.0})\n"
            "print('running', flush=True)\n"
            "try:\n"
            "    fragsim.run(cfg, sys.argv[1], threads=1)\n"
            "except KeyboardInterrupt:\n"
            "    print('interrupted', flush=True)\n")
    p = subprocess.Popen([sys.executable, "-c", code, str(tmp_path)], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                         text=True)
    try:
        assert p.stdout.readline() == "running\n"
        time.sleep(0.5)
        p.send_signal(signal.SIGINT)
        out, err = p.communicate(timeout=30)
    finally:
        p.kill()
    assert p.returncode == 0 and out == "interrupted\n", err
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["complete"] is False and summary["stop_reason"] == "interrupted"
    assert (tmp_path / "checkpoint.bin").exists() and 0 < summary["steps"] < 10**6
