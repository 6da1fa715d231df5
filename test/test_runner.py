"""``twbr`` as a user runs it: real processes, a leased domain, no orphans."""

from __future__ import annotations

import json

from conftest import run_exe


def test_fall_scenario_end_to_end(tmp_path):
    res = run_exe("twbr", "run", "fall", "--json", "--out", str(tmp_path), timeout=120)
    assert res.returncode == 0, res.stdout + res.stderr
    out = json.loads(res.stdout.strip().splitlines()[-1])
    assert out["fell"] and out["fall_direction"] == "forward"
    assert 0.2 < out["fall_time"] < 1.0
    assert out["rolled"] < 0  # the axle recoils backwards
    assert (tmp_path / "logs" / "plant.log").exists()


def test_bad_scenario_is_one_line():
    res = run_exe("twbr", "run", "no_such_scenario", timeout=60)
    assert res.returncode == 2
    assert res.stderr.strip().count("\n") == 0 and "unknown scenario" in res.stderr


def test_scenarios_lists_fall():
    res = run_exe("twbr", "scenarios", timeout=60)
    assert res.returncode == 0 and "fall" in res.stdout
