"""HSMC (thesis eqs. 93-103) and LQR on the model, no DDS."""

from __future__ import annotations

import numpy as np
import pytest
import yaml

from twbr_ros.closed_loop import run_loop
from twbr_ros.controllers import Reference, make_controller
from twbr_ros.controllers.model_based import affine_terms
from twbr_ros.disturbance import Step
from twbr_ros.estimation import Measurement
from twbr_ros.model import _generated as gen
from twbr_ros.model.params import RobotParams
from twbr_ros.plant_core import PlantConfig
from twbr_ros.resources import config_path

RATE = 500.0


def law(name: str, **over):
    g = {**yaml.safe_load(config_path(f"{name}.yaml").read_text()), **over}
    return make_controller(name, g, RobotParams(), 1 / RATE, 0.0)


def test_affine_terms_reproduce_the_model():
    r = RobotParams()
    f1, b1, f2, b2, f3, b3 = affine_terms(r, 0.2, 0.5, -0.3, 0.4)
    u, phi = 3.0, 0.2
    tl, tr = u / 2 - phi / r.d, u / 2 + phi / r.d
    vd, ad, td = gen.accel_nonlinear(0.2, 0.5, -0.3, 0.4, tl, tr, 0.0, 0.0, 0.0, r.as_tuple())
    assert (ad, vd, td) == pytest.approx((f1 + b1 * u, f2 + b2 * u, f3 + b3 * phi))
    assert b1 < 0 < b2 and b3 > 0


def test_switching_law_gives_the_reaching_dynamics_of_eq_102():
    c = law("hsmc", boundary_layer=0.0)
    g = c.g
    m = Measurement(0.0, 0.05, 0.1, 0.0, 0.0, 0.2, 0.0, 0.0)
    tl, tr = c.compute(m, Reference(0.0, 0.0))
    u = tl + tr
    f1, b1, f2, b2, *_ = affine_terms(c.robot, m.pitch, m.v, m.pitch_rate, m.yaw_rate)
    s_dot = g["a"] * (g["lambda1"] * m.pitch_rate + f1 + b1 * u) + (g["lambda2"] * m.v + f2 + b2 * u)
    s = g["a"] * (g["lambda1"] * m.pitch + m.pitch_rate) + (g["lambda2"] * c.e_x + m.v)
    assert s_dot == pytest.approx(-g["k1"] * s - g["eta1"] * np.sign(s), rel=1e-9)


@pytest.mark.parametrize("name", ["hsmc", "lqr"])
def test_balances_from_a_lean_and_tracks_speed(name):
    log = run_loop(law(name), PlantConfig(initial_pitch=0.05, torque_limit=50.0), lambda t, s: Reference(0.5 if t > 2 else 0.0, 0.3 if t > 5 else 0.0), 10.0, RATE)
    assert not log.fell
    late = log.state[log.t > 8.0]
    assert np.mean(late[:, 6]) == pytest.approx(0.5, abs=0.1)
    assert np.mean(late[:, 8]) == pytest.approx(0.3, abs=0.05)


def test_boundary_layer_tames_chattering():
    def chatter(width: float) -> float:
        log = run_loop(law("hsmc", boundary_layer=width), PlantConfig(initial_pitch=0.02, torque_limit=50.0), lambda t, s: Reference(), 4.0, RATE)
        assert not log.fell
        u = log.torque.sum(axis=1)[log.t > 2.0]
        return float(np.sum(np.abs(np.diff(u))))  # total variation of u [N m] at rest

    assert chatter(0.05) < 0.2 * chatter(0.0)


def test_lqr_holds_step_and_ramp_pushes():
    for push in (Step(5.0, 1.0).force, lambda t: min(2.0 * t, 20.0)):
        log = run_loop(law("lqr"), PlantConfig(torque_limit=50.0), lambda t, s: Reference(), 10.0, RATE, push=push)
        assert not log.fell and np.max(np.abs(log.state[:, 3])) < 0.3


def test_adaptive_switching_gain_grows_under_a_sustained_push_and_stays_bounded():
    c = law("hsmc_adaptive")
    log = run_loop(c, PlantConfig(torque_limit=50.0), lambda t, s: Reference(), 6.0, RATE, push=lambda t: min(2.0 * t, 20.0))
    assert not log.fell
    assert c.g["eta1"] < c.eta <= c.eta_max  # grew above the thesis' eta1, within its bound
    calm = law("hsmc_adaptive")
    run_loop(calm, PlantConfig(), lambda t, s: Reference(), 3.0, RATE)
    assert calm.eta < c.eta


def test_sliding_surface_zero_dynamics_table4_unstable_ours_stable():
    from twbr_ros.controllers.model_based import sliding_zero_dynamics

    r = RobotParams()
    assert max(sliding_zero_dynamics(r, 2.225, 1.8, 5.5).real) > 0  # thesis Table 4 on this model
    g = yaml.safe_load(config_path("hsmc.yaml").read_text())
    assert max(sliding_zero_dynamics(r, g["a"], g["lambda1"], g["lambda2"]).real) < -1.0


def test_hsmc_rejects_the_impulse_train_in_process():
    from twbr_ros.disturbance import Impulse

    log = run_loop(law("hsmc"), PlantConfig(torque_limit=50.0), lambda t, s: Reference(), 10.0, RATE, push=Impulse().force)
    assert not log.fell
    assert np.max(np.abs(log.state[:, 3])) < 0.7  # thesis: max pitch 0.6 rad
