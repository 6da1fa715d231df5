"""The real multi-process graph: plant, odometry, planner and controller, each started through its
entry point by ``twbr run`` (launch-free), in lockstep on a leased domain."""

from __future__ import annotations

import json

import pytest

from conftest import run_exe


def run_json(*args: str, timeout: float = 300) -> dict:
    res = run_exe("twbr", "run", *args, "--json", timeout=timeout)
    assert res.stdout.strip(), res.stderr
    return json.loads(res.stdout.strip().splitlines()[-1]) | {"returncode": res.returncode}


@pytest.fixture(scope="module")
def navigate_runs(tmp_path_factory):
    a = run_json("navigate", "--controller", "pid", "--seed", "3", "--out", str(tmp_path_factory.mktemp("nav_a")))
    b = run_json("navigate", "--controller", "pid", "--seed", "3", "--out", str(tmp_path_factory.mktemp("nav_b")))
    return a, b


def test_navigate_with_pid_reaches_the_target_upright(navigate_runs):
    out, _ = navigate_runs
    assert out["returncode"] == 0 and out["passed"], out["failures"]
    assert out["reached"] and out["time_to_reach"] <= 30.0
    assert out["max_abs_pitch"] < 0.15
    assert not out["fell"]
    assert out["sim_time"] == pytest.approx(30.0, abs=0.05)


def test_same_seed_gives_the_same_summary(navigate_runs):
    a, b = navigate_runs
    for key in ("reached", "time_to_reach", "final_distance", "min_distance", "max_abs_pitch", "rms_speed_error", "rms_yaw_rate_error", "odometry_drift"):
        assert a[key] == b[key], key


def test_odometry_drift_is_small(navigate_runs):
    out, _ = navigate_runs
    assert out["odometry_drift"] < 0.05  # metres after ~20 m of driving, noise-free sensors


def test_balance_catches_a_lean_and_composition_changes_nothing():
    out = run_json("balance", timeout=120)
    assert out["passed"] and not out["fell"]
    assert abs(out["pitch_at_end"]) < 0.01
    single = run_json("balance", "--single-process", timeout=120)
    for key in ("pitch_at_end", "rolled", "fell", "samples"):
        assert single[key] == out[key], key


def test_pid_rejects_the_impulse_train_on_the_real_graph():
    out = run_json("impulse", "--controller", "pid", timeout=180)
    assert not out["fell"]
    assert out["largest_rejected"] >= 50.0  # the thesis PID rejected 50 N and fell at 75 N
    assert out["max_abs_force"] == 225.0  # the disturbance node really pushed, up to the cap


def test_lqr_holds_the_ramp_on_the_real_graph():
    out = run_json("ramp", "--controller", "lqr", timeout=180)
    assert out["passed"] and not out["fell"]
    assert out["max_abs_force"] == pytest.approx(20.0)


def test_hsmc_rejects_the_whole_impulse_train_on_the_real_graph():
    out = run_json("impulse", "--controller", "hsmc", timeout=180)
    assert out["passed"] and not out["fell"]
    assert out["largest_rejected"] >= 200.0
    assert out["max_abs_pitch"] < 0.7  # thesis: 0.6 rad


def test_hsmc_adaptive_holds_the_ramp_without_running_away():
    out = run_json("ramp", "--controller", "hsmc_adaptive", timeout=180)
    assert out["passed"] and not out["fell"]
    assert abs(out["final_speed"]) < 0.2  # the fixed-gain thesis HSMC's speed diverged here
