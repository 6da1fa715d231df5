"""Disturbance profiles (thesis impulse train, step, ramp) and their wrench on the model."""

from __future__ import annotations

import pytest

from twbr_ros.disturbance import CsvProfile, Impulse, Ramp, Sine, Step


def test_thesis_impulse_train():
    p = Impulse()  # 25 N rising by 25 N, every 1 s from t = 1, 5 % wide, alternating, up to 225 N
    assert p.force(0.99) == 0.0
    assert p.force(1.0) == 25.0 and p.force(1.049) == 25.0 and p.force(1.051) == 0.0
    assert p.force(2.01) == -50.0 and p.force(3.02) == 75.0
    assert p.force(9.0) == 225.0 and p.force(10.0) == -225.0  # capped
    # impulse (N s) of the k-th pulse = magnitude x width x period
    dt = 1e-4
    area = sum(abs(p.force(3.0 + i * dt)) * dt for i in range(int(0.1 / dt)))
    assert area == pytest.approx(75 * 0.05, rel=1e-2)


def test_step_ramp_sine():
    assert Step(5.0, 1.0).force(0.5) == 0.0 and Step(5.0, 1.0).force(1.0) == 5.0
    r = Ramp(2.0, 0.0, 20.0)
    assert r.force(5.0) == 10.0 and r.force(10.0) == 20.0 and r.force(30.0) == 20.0
    assert Sine(2.0, 1.0).force(0.25) == pytest.approx(2.0)


def test_csv_profile(tmp_path):
    f = tmp_path / "push.csv"
    f.write_text("time,force\n0.0,0.0\n1.0,10.0\n2.0,0.0\n")
    p = CsvProfile(f)
    assert p.force(0.5) == 5.0 and p.force(1.5) == 5.0 and p.force(3.0) == 0.0
    f.write_text("time,force\n0,1\n1,banana\n")
    with pytest.raises(ValueError, match="bad row"):
        CsvProfile(f)
