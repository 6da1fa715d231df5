"""Physical truths of the TWBR model (DESIGN §3) and the derivation behind it."""

from __future__ import annotations

import math

import numpy as np
import pytest

from twbr_ros.model import _generated as gen
from twbr_ros.model.dynamics import (
    StateIndex as S,
    TWBRModel,
    Wrench,
    body_twist,
    initial_state,
    kernels,
    wheel_speeds,
)
from twbr_ros.model.params import ParameterError, RobotParams


def design_form(p: RobotParams, alpha, v, ad, td, tl, tr, qv=0.0, qa=0.0, qt=0.0):
    """DESIGN §3 transcribed by hand (typos fixed), solved for the accelerations."""
    m, M, g, L, Ix, Iy, Iz, K, J, d, r, mu = p.as_tuple()
    u, phi = tl + tr, d * (tr - tl) / 2
    sa, ca = math.sin(alpha), math.cos(alpha)
    m11, m12, m22 = m + 2 * M + 2 * J / r**2, m * L * ca, Iy + m * L**2
    m33 = Iz + 2 * K + (M + J / r**2) * d**2 / 2 + (Ix + m * L**2 - Iz) * sa**2
    f1 = u / r + m * L * sa * (ad**2 + td**2) - (2 * mu / r) * (v / r - ad) + qv
    f2 = -u + m * g * L * sa + (Ix - Iz + m * L**2) * sa * ca * td**2 + 2 * mu * (v / r - ad) + qa
    f3 = phi / r - m * L * v * td * sa - 2 * (Ix - Iz + m * L**2) * sa * ca * ad * td - mu * d**2 * td / (2 * r**2) + qt
    vd, add = np.linalg.solve([[m11, m12], [m12, m22]], [f1, f2])
    return vd, add, f3 / m33


def random_states(n: int, seed: int = 1, amax: float = 1.2):
    rng = np.random.default_rng(seed)
    return [
        (rng.uniform(-amax, amax), rng.uniform(-3, 3), rng.uniform(-5, 5), rng.uniform(-3, 3), rng.uniform(-20, 20), rng.uniform(-20, 20))
        for _ in range(n)
    ]


def test_generated_code_is_current_and_matches_fresh_derivation():
    from twbr_ros.model import derive

    assert derive.GENERATED.read_text() == derive.generate(), "run: python -m twbr_ros.model.derive"


def test_generated_equations_match_design_form_at_random_states():
    p = RobotParams(mu=0.05)
    for alpha, v, ad, td, tl, tr in random_states(500):
        got = gen.accel_nonlinear(alpha, v, ad, td, tl, tr, 1.5, -0.7, 0.3, p.as_tuple())
        want = design_form(p, alpha, v, ad, td, tl, tr, 1.5, -0.7, 0.3)
        np.testing.assert_allclose(got, want, rtol=1e-10, atol=1e-10)


def test_compiled_and_python_kernels_agree():
    s0 = initial_state(0.2)
    s0[S.V], s0[S.THETA_DOT] = 0.3, 0.5
    a = TWBRModel(compiled=True).step(s0, 1.0, 1.0, -0.5)
    b = TWBRModel(compiled=False).step(s0, 1.0, 1.0, -0.5)
    np.testing.assert_allclose(a, b, rtol=1e-12, atol=1e-12)


@pytest.mark.parametrize("yaw_rate", [0.0, 1.5])
def test_energy_is_conserved_without_friction_or_input(yaw_rate):
    model = TWBRModel(params=RobotParams(mu=0.0), physics_dt=1e-3)
    s = initial_state(0.3)
    s[S.THETA_DOT] = yaw_rate
    s[S.V] = 0.4
    e0 = model.energy(s)
    energies = []
    for _ in range(50):
        s = model.step(s, 0.1)
        energies.append(model.energy(s))
    drift = max(abs(e - e0) for e in energies) / abs(e0)
    assert drift < 1e-6
    # and it really moved: a full fall through the bottom and back
    assert abs(s[S.ALPHA] - 0.3) > 0.1


def test_friction_dissipates_energy():
    model = TWBRModel(params=RobotParams(mu=0.05))
    s = initial_state(0.3)
    e = [model.energy(s)]
    for _ in range(30):
        s = model.step(s, 0.1)
        e.append(model.energy(s))
    assert all(b <= a + 1e-9 for a, b in zip(e, e[1:]))
    assert e[-1] < e[0] - 0.1


@pytest.mark.parametrize("lean", [0.05, -0.05])
def test_robot_falls_the_way_it_leans(lean):
    model = TWBRModel()
    s = model.step(initial_state(lean), 0.6)
    assert np.sign(s[S.ALPHA]) == np.sign(lean)
    assert abs(s[S.ALPHA]) > 0.5
    # with free wheels the axle recoils against the fall
    assert np.sign(s[S.X]) == -np.sign(lean)


def test_torque_signs():
    model = TWBRModel()
    s = initial_state(0.0)
    vd, add, tdd = model.accelerations(s, 1.0, 1.0)
    assert vd > 0 and add < 0 and tdd == pytest.approx(0.0, abs=1e-12)
    vd, add, tdd = model.accelerations(s, -1.0, 1.0)
    assert tdd > 0 and vd == pytest.approx(0.0, abs=1e-12)


def test_linearized_and_nonlinear_agree_for_small_pitch():
    nl, lin = TWBRModel(model="nonlinear"), TWBRModel(model="linearized")
    for alpha, v, ad, td, tl, tr in random_states(300, seed=4, amax=0.05):
        s = initial_state(alpha)
        s[S.V], s[S.ALPHA_DOT], s[S.THETA_DOT] = v, ad * 0.1, td * 0.1
        a = np.array(nl.accelerations(s, tl, tr))
        b = np.array(lin.accelerations(s, tl, tr))
        assert np.all(np.abs(a - b) <= 2e-2 * (0.1 + np.abs(a)))  # O(alpha^2) terms dropped
    s0 = initial_state(0.001)
    a, b = nl.step(s0, 0.3), lin.step(s0, 0.3)
    assert 0.01 < a[S.ALPHA] < 0.05
    assert abs(a[S.ALPHA] - b[S.ALPHA]) < 1e-3 * abs(a[S.ALPHA])
    # and they differ where small-angle approximations break down
    a = np.array(nl.accelerations(initial_state(0.8)))
    b = np.array(lin.accelerations(initial_state(0.8)))
    assert np.max(np.abs(a - b) / (np.abs(a) + 1e-9)) > 0.05


def test_open_loop_fall_matches_unstable_eigenvalue():
    model = TWBRModel(physics_dt=5e-4)
    A, _ = model.upright_linearization()
    lam = max(np.linalg.eigvals(A).real)
    assert lam > 0
    s = initial_state(1e-5)
    t, ts, al = 0.0, [], []
    for _ in range(300):
        s = model.step(s, 0.005)
        t += 0.005
        ts.append(t)
        al.append(s[S.ALPHA])
    ts, al = np.array(ts), np.array(al)
    window = (ts > 0.6) & (np.abs(al) < 1e-2)
    rate = np.polyfit(ts[window], np.log(al[window]), 1)[0]
    assert rate == pytest.approx(lam, rel=0.01)


def test_wheel_kinematics_and_no_drift_along_trajectory():
    p = RobotParams()
    model = TWBRModel(params=p)
    s = initial_state(0.0)
    s[S.V], s[S.THETA_DOT] = 0.5, 0.8
    prev = s.copy()
    path = 0.0
    for _ in range(2000):
        s = model.step(s, 0.001, 0.2, 0.5)
        dx, dy = s[S.X] - prev[S.X], s[S.Y] - prev[S.Y]
        heading = 0.5 * (s[S.THETA] + prev[S.THETA])
        ds = model.derivative(s)
        assert abs(-ds[S.X] * math.sin(s[S.THETA]) + ds[S.Y] * math.cos(s[S.THETA])) < 1e-12  # no slip
        path += dx * math.cos(heading) + dy * math.sin(heading)
        prev = s.copy()
    gl, gr = s[S.GAMMA_L], s[S.GAMMA_R]
    assert p.r * (gl + gr) / 2 == pytest.approx(path, rel=1e-4)
    assert p.r * (gr - gl) / p.d == pytest.approx(s[S.THETA], rel=1e-9)
    wl, wr = wheel_speeds(s[S.V], s[S.THETA_DOT], p)
    assert body_twist(wl, wr, p) == pytest.approx((s[S.V], s[S.THETA_DOT]))
    assert wl < wr  # turning left (CCW): the left wheel, at +y, is on the inside


def test_wrench_generalized_forces():
    p = RobotParams()
    f = 10.0
    for alpha in (0.0, 0.3, -0.5):
        for theta in (0.0, 1.0):
            fw = (f * math.cos(theta), f * math.sin(theta), 0.0)
            qv, qa, qt = gen.wrench_to_generalized(alpha, theta, 0.0, *fw, 0.0, 0.0, 0.0, p.as_tuple())
            assert (qv, qa, qt) == pytest.approx((f, 0.0, 0.0), abs=1e-12)
            qv, qa, qt = gen.wrench_to_generalized(alpha, theta, 0.4, *fw, 0.0, 0.0, 2.0, p.as_tuple())
            assert (qv, qa, qt) == pytest.approx((f, f * 0.4 * math.cos(alpha), 2.0), abs=1e-12)
    # a push forward at the axle speeds the robot up and tips the body back
    model = TWBRModel()
    vd, add, _ = model.accelerations(initial_state(0.0), wrench=Wrench(force=(20.0, 0.0, 0.0)))
    assert vd > 0 and add < 0


def test_torque_saturation():
    model = TWBRModel(torque_limit=2.0)
    free = TWBRModel()
    s = initial_state(0.0)
    assert model.accelerations(s, 100.0, 100.0) == pytest.approx(free.accelerations(s, 2.0, 2.0))


def test_params_validation(tmp_path):
    with pytest.raises(ParameterError, match="m must be > 0"):
        RobotParams(m=-1.0)
    with pytest.raises(ParameterError, match="mu"):
        RobotParams(mu=-0.1)
    bad = tmp_path / "robot.yaml"
    bad.write_text("body_mass: 5\nwheel_masss: 0.2\n")
    with pytest.raises(ParameterError, match="unknown key 'wheel_masss'"):
        RobotParams.from_yaml(bad)
    bad.write_text("body_inertia: [1, 2]\n")
    with pytest.raises(ParameterError, match="body_inertia"):
        RobotParams.from_yaml(bad)
    bad.write_text("body_mass: heavy\n")
    with pytest.raises(ParameterError, match="must be a number"):
        RobotParams.from_yaml(bad)


def test_config_robot_yaml_is_table_1():
    from twbr_ros.model.params import default_robot_yaml

    p = RobotParams.from_yaml(default_robot_yaml())
    assert (p.m, p.M, p.L, p.d, p.r) == (6.575, 0.2121, 0.3895, 0.15, 0.11)
    assert (p.Ix, p.Iy, p.Iz, p.K, p.J) == (1.128e-1, 1.248e-1, 4.641e-3, 5.229e-3, 2.651e-4)


def test_kernels_without_numba_are_plain_python():
    deriv, integrate = kernels(compiled=False)
    assert not hasattr(integrate, "signatures")
