"""The PID law: loop mechanics and closed-loop outcomes on the model (no DDS)."""

from __future__ import annotations

import math

import numpy as np
import pytest
import yaml

from twbr_ros.closed_loop import run_loop
from twbr_ros.controllers import ControllerError, Reference, make_controller
from twbr_ros.controllers.pid import PID
from twbr_ros.model.params import RobotParams
from twbr_ros.plant_core import PlantConfig
from twbr_ros.resources import config_path

RATE = 500.0


def gains():
    return yaml.safe_load(config_path("pid.yaml").read_text())


def pid(**over):
    return make_controller("pid", {**gains(), **over}, RobotParams(), 1 / RATE, 50.0)


def test_unknown_controller_lists_valid_names():
    with pytest.raises(ControllerError, match="valid: .*pid"):
        make_controller("fuzzy", {}, RobotParams(), 0.002, 50.0)


def test_anti_windup_bounds_the_integral_while_saturated():
    loop = PID(kp=1.0, ki=10.0, kd=0.0, limit=1.0)
    for _ in range(10000):
        out = loop.update(5.0, 0.0, 0.01)
    assert out == 1.0
    assert abs(loop.integral) <= 2 * loop.limit / loop.ki + 1e-12
    # and it recovers promptly when the error reverses
    outs = [loop.update(-0.5, 0.0, 0.01) for _ in range(30)]
    assert outs[-1] < 0


def test_derivative_acts_on_the_measurement_not_the_setpoint():
    loop = PID(kp=0.0, ki=0.0, kd=2.0)
    assert loop.update(10.0, 0.0, 0.01) == 0.0  # a setpoint step gives no derivative kick
    assert loop.update(0.0, 3.0, 0.01) == pytest.approx(-6.0)


def test_balances_from_a_lean_and_holds_still():
    log = run_loop(pid(), PlantConfig(initial_pitch=0.05), lambda t, s: Reference(), 6.0, RATE)
    assert not log.fell
    assert np.max(np.abs(log.state[:, 3])) < 0.15
    last = log.state[log.t > 4.0]
    assert np.max(np.abs(last[:, 3])) < 0.01 and np.max(np.abs(last[:, 6])) < 0.1


def test_tracks_forward_speed_and_yaw_rate():
    log = run_loop(pid(), PlantConfig(), lambda t, s: Reference(1.0, 0.5), 10.0, RATE)
    assert not log.fell
    late = log.state[log.t > 7.0]
    assert np.mean(late[:, 6]) == pytest.approx(1.0, abs=0.1)
    assert np.mean(late[:, 8]) == pytest.approx(0.5, abs=0.05)
    assert np.max(np.abs(log.state[:, 3])) < 0.15


def test_torque_is_saturated():
    log = run_loop(pid(), PlantConfig(initial_pitch=0.1), lambda t, s: Reference(), 1.0, RATE)
    assert np.max(np.abs(log.torque)) <= 50.0
