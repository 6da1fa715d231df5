"""Numeric TWBR model: state layout, derivatives and fixed-step RK4 integration.

The equations come from :mod:`twbr_ros.model._generated` (written by
:mod:`twbr_ros.model.derive`); this module only integrates them. The same generated functions run
on floats here (compiled with numba when it is installed) and on numpy arrays in
:mod:`twbr_ros.model.batched`.

State vector (9 floats, SI units), see :class:`StateIndex`::

    x, y       axle midpoint in the world frame [m]
    theta      heading (yaw), counter-clockwise about +z [rad]
    alpha      body pitch, > 0 leaning forward (+x) [rad]
    gamma_l/r  absolute wheel angles (rolling forward is positive) [rad]
    v          forward speed of the axle midpoint [m/s]
    alpha_dot  pitch rate [rad/s]
    theta_dot  yaw rate [rad/s]
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import IntEnum
from typing import Callable, NamedTuple

import numpy as np

from twbr_ros.model import _generated as gen
from twbr_ros.model.params import RobotParams

try:  # numba is a hard dependency of the pip install, optional in a colcon workspace.
    import numba

    HAVE_NUMBA = True
except ImportError:  # pragma: no cover - exercised only without numba
    numba = None
    HAVE_NUMBA = False

MODELS = ("nonlinear", "linearized")


class StateIndex(IntEnum):
    X = 0
    Y = 1
    THETA = 2
    ALPHA = 3
    GAMMA_L = 4
    GAMMA_R = 5
    V = 6
    ALPHA_DOT = 7
    THETA_DOT = 8


N_STATE = len(StateIndex)


class Wrench(NamedTuple):
    """An external wrench in the world frame: force [N] at the body point at height ``h`` [m] on
    the body axis (``h = 0``: the axle midpoint), plus a moment [N m]."""

    force: tuple[float, float, float] = (0.0, 0.0, 0.0)
    moment: tuple[float, float, float] = (0.0, 0.0, 0.0)
    height: float = 0.0


ZERO_WRENCH = Wrench()


def initial_state(pitch: float = 0.0, x: float = 0.0, y: float = 0.0, yaw: float = 0.0) -> np.ndarray:
    """A state at rest with the given pose and pitch."""
    s = np.zeros(N_STATE)
    s[StateIndex.X], s[StateIndex.Y], s[StateIndex.THETA], s[StateIndex.ALPHA] = x, y, yaw, pitch
    return s


def _make_kernels(jit: Callable[[Callable], Callable]):
    acc_nl = jit(gen.accel_nonlinear)
    acc_lin = jit(gen.accel_linearized)
    w2q = jit(gen.wrench_to_generalized)

    def deriv(s, out, tau_l, tau_r, f, mom, h, p, linear):
        alpha = s[3]
        theta = s[2]
        v = s[6]
        ad = s[7]
        td = s[8]
        qv, qa, qt = w2q(alpha, theta, h, f[0], f[1], f[2], mom[0], mom[1], mom[2], p)
        if linear:
            vd, add, tdd = acc_lin(alpha, v, ad, td, tau_l, tau_r, qv, qa, qt, p)
        else:
            vd, add, tdd = acc_nl(alpha, v, ad, td, tau_l, tau_r, qv, qa, qt, p)
        r = p[10]
        d = p[9]
        out[0] = v * math.cos(theta)
        out[1] = v * math.sin(theta)
        out[2] = td
        out[3] = ad
        out[4] = (v - 0.5 * d * td) / r
        out[5] = (v + 0.5 * d * td) / r
        out[6] = vd
        out[7] = add
        out[8] = tdd

    deriv = jit(deriv)

    def integrate(s, tau_l, tau_r, f, mom, h, p, dt, n, linear):
        k1 = np.empty(9)
        k2 = np.empty(9)
        k3 = np.empty(9)
        k4 = np.empty(9)
        tmp = np.empty(9)
        x = s.copy()
        for _ in range(n):
            deriv(x, k1, tau_l, tau_r, f, mom, h, p, linear)
            for i in range(9):
                tmp[i] = x[i] + 0.5 * dt * k1[i]
            deriv(tmp, k2, tau_l, tau_r, f, mom, h, p, linear)
            for i in range(9):
                tmp[i] = x[i] + 0.5 * dt * k2[i]
            deriv(tmp, k3, tau_l, tau_r, f, mom, h, p, linear)
            for i in range(9):
                tmp[i] = x[i] + dt * k3[i]
            deriv(tmp, k4, tau_l, tau_r, f, mom, h, p, linear)
            for i in range(9):
                x[i] = x[i] + dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
        return x

    return deriv, jit(integrate)


_KERNELS: dict[bool, tuple[Callable, Callable]] = {}


def kernels(compiled: bool | None = None) -> tuple[Callable, Callable]:
    """``(deriv, integrate)``: numba-compiled when ``compiled`` (default: when numba is present)."""
    use = HAVE_NUMBA if compiled is None else compiled
    if use and not HAVE_NUMBA:
        raise RuntimeError("numba is not installed; install twbr_ros with its default dependencies")
    if use not in _KERNELS:
        jit = numba.njit(cache=True, fastmath=False) if use else (lambda fn: fn)
        _KERNELS[use] = _make_kernels(jit)
    return _KERNELS[use]


def saturate(tau: float, limit: float) -> float:
    """Clip a wheel torque to ``[-limit, limit]``; ``limit <= 0`` or ``inf`` means no limit."""
    if limit <= 0 or math.isinf(limit):
        return tau
    return min(max(tau, -limit), limit)


@dataclass
class TWBRModel:
    """The robot's equations with a fixed-step RK4 integrator.

    Parameters
    ----------
    params : rigid-body parameters
    model : ``"nonlinear"`` (full model) or ``"linearized"`` (thesis eqs. 49-53)
    physics_dt : RK4 step [s]
    torque_limit : per-wheel torque limit [N m]; ``<= 0`` or ``inf`` for none
    compiled : use numba (default: when installed)
    """

    params: RobotParams = field(default_factory=RobotParams)
    model: str = "nonlinear"
    physics_dt: float = 1e-3
    torque_limit: float = math.inf
    compiled: bool | None = None

    def __post_init__(self) -> None:
        if self.model not in MODELS:
            raise ValueError(f"model must be one of {', '.join(MODELS)}, got {self.model!r}")
        if not (self.physics_dt > 0 and math.isfinite(self.physics_dt)):
            raise ValueError(f"physics_dt must be > 0, got {self.physics_dt}")
        self._p = self.params.as_tuple()
        self._deriv, self._integrate = kernels(self.compiled)
        self._linear = self.model == "linearized"
        self._zero3 = np.zeros(3)
        self._inv_dt = 1.0 / self.physics_dt

    def _wrench_arrays(self, wrench: Wrench) -> tuple[np.ndarray, np.ndarray, float]:
        if wrench is ZERO_WRENCH:
            return self._zero3, self._zero3, 0.0
        return np.asarray(wrench.force, float), np.asarray(wrench.moment, float), float(wrench.height)

    def derivative(
        self, state: np.ndarray, tau_l: float = 0.0, tau_r: float = 0.0, wrench: Wrench = ZERO_WRENCH
    ) -> np.ndarray:
        """State derivative at ``state`` with wheel torques held (saturated) and a wrench."""
        out = np.empty(N_STATE)
        tl, tr = float(saturate(tau_l, self.torque_limit)), float(saturate(tau_r, self.torque_limit))
        f, m, h = self._wrench_arrays(wrench)
        self._deriv(np.asarray(state, dtype=float), out, tl, tr, f, m, h, self._p, self._linear)
        return out

    def step(
        self,
        state: np.ndarray,
        duration: float,
        tau_l: float = 0.0,
        tau_r: float = 0.0,
        wrench: Wrench = ZERO_WRENCH,
    ) -> np.ndarray:
        """Integrate ``duration`` seconds with the inputs held, in RK4 steps of at most physics_dt."""
        if duration <= 0:
            return np.array(state, dtype=float)
        n = max(1, math.ceil(duration * self._inv_dt - 1e-9))
        lim = self.torque_limit
        tl, tr = float(saturate(tau_l, lim)), float(saturate(tau_r, lim))
        f, m, h = self._wrench_arrays(wrench)
        return self._integrate(state, tl, tr, f, m, h, self._p, duration / n, n, self._linear)

    def energy(self, state: np.ndarray) -> float:
        """Total mechanical energy [J]."""
        s = state
        return float(gen.energy(s[StateIndex.ALPHA], s[StateIndex.V], s[StateIndex.ALPHA_DOT], s[StateIndex.THETA_DOT], self._p)[0])

    def accelerations(
        self, state: np.ndarray, tau_l: float = 0.0, tau_r: float = 0.0, wrench: Wrench = ZERO_WRENCH
    ) -> tuple[float, float, float]:
        """(v_dot, alpha_ddot, theta_ddot) at ``state``."""
        d = self.derivative(state, tau_l, tau_r, wrench)
        return float(d[StateIndex.V]), float(d[StateIndex.ALPHA_DOT]), float(d[StateIndex.THETA_DOT])

    def upright_linearization(self) -> tuple[np.ndarray, np.ndarray]:
        """``(A, B)`` of ``d/dt (v, alpha, alpha_dot, theta_dot) = A z + B (tau_l, tau_r)`` about
        upright rest, by central differences of the model's own equations."""
        def f(z: np.ndarray, u: np.ndarray) -> np.ndarray:
            s = np.zeros(N_STATE)
            s[StateIndex.V], s[StateIndex.ALPHA], s[StateIndex.ALPHA_DOT], s[StateIndex.THETA_DOT] = z
            d = self.derivative(s, u[0], u[1])
            return np.array([d[StateIndex.V], d[StateIndex.ALPHA], d[StateIndex.ALPHA_DOT], d[StateIndex.THETA_DOT]])

        eps = 1e-6
        z0, u0 = np.zeros(4), np.zeros(2)
        a = np.column_stack([(f(z0 + eps * e, u0) - f(z0 - eps * e, u0)) / (2 * eps) for e in np.eye(4)])
        b = np.column_stack([(f(z0, u0 + eps * e) - f(z0, u0 - eps * e)) / (2 * eps) for e in np.eye(2)])
        return a, b


def wheel_speeds(v: float, theta_dot: float, params: RobotParams) -> tuple[float, float]:
    """Absolute wheel rates (gamma_dot_L, gamma_dot_R) [rad/s] from forward speed and yaw rate
    (DESIGN eqs. 12-16 with d/2; the left wheel sits at +y)."""
    return (v - 0.5 * params.d * theta_dot) / params.r, (v + 0.5 * params.d * theta_dot) / params.r


def body_twist(gamma_dot_l: float, gamma_dot_r: float, params: RobotParams) -> tuple[float, float]:
    """Inverse of :func:`wheel_speeds`: (v [m/s], theta_dot [rad/s])."""
    return params.r * (gamma_dot_l + gamma_dot_r) / 2, params.r * (gamma_dot_r - gamma_dot_l) / params.d
