"""Model-based laws: the thesis' aggregated hierarchical sliding mode controller (eqs. 93-103)
and an LQR baseline. Both use the model core evaluated with the controller's own nominal
parameters (never the plant's truth)."""

from __future__ import annotations

import math

import numpy as np

from twbr_ros.controllers.base import Controller, ControllerError, Reference, register
from twbr_ros.estimation import Measurement
from twbr_ros.model import _generated as gen
from twbr_ros.model.params import RobotParams


def affine_terms(robot: RobotParams, alpha: float, v: float, alpha_dot: float, theta_dot: float) -> tuple[float, float, float, float, float, float]:
    """(f1, b1, f2, b2, f3, b3) of alpha_ddot = f1 + b1 u, v_dot = f2 + b2 u, theta_ddot = f3 + b3 phi
    (u = tau_L + tau_R, phi = d (tau_R - tau_L) / 2): the equations are affine in the inputs, so
    two evaluations give them exactly."""
    p = robot.as_tuple()
    d = robot.d
    v0, a0, t0 = gen.accel_nonlinear(alpha, v, alpha_dot, theta_dot, 0.0, 0.0, 0.0, 0.0, 0.0, p)
    vu, au, _ = gen.accel_nonlinear(alpha, v, alpha_dot, theta_dot, 0.5, 0.5, 0.0, 0.0, 0.0, p)  # u = 1
    _, _, tp = gen.accel_nonlinear(alpha, v, alpha_dot, theta_dot, -1.0 / d, 1.0 / d, 0.0, 0.0, 0.0, p)  # phi = 1
    return a0, au - a0, v0, vu - v0, t0, tp - t0


def sliding_zero_dynamics(robot: RobotParams, a: float, lambda1: float, lambda2: float) -> np.ndarray:
    """Eigenvalues of the motion confined to S = a s1 + s2 = 0 about upright rest.

    Eliminating u between the pitch and speed equations leaves alpha_ddot + c v_dot = G alpha
    (c = -b1/b2, G from the gravity terms); with S = 0 fixing e_x_dot = v, the states
    (alpha, alpha_dot, e_x) evolve linearly. The aggregated surface is only useful if these
    eigenvalues have negative real parts: reaching S = 0 then brings pitch and speed error to rest.
    """
    f1, b1, f2, b2, _, _ = affine_terms(robot, 0.0, 0.0, 0.0, 0.0)
    eps = 1e-6
    f1a, _, f2a, _, _, _ = affine_terms(robot, eps, 0.0, 0.0, 0.0)
    c = -b1 / b2
    g = ((f1a - f1) + c * (f2a - f2)) / eps
    k = 1.0 - c * a
    m = np.zeros((3, 3))
    m[0, 1] = 1.0
    m[1, 0] = -(c * a * lambda1 * lambda2 - g) / k
    m[1, 1] = -(c * a * lambda2 - c * a * lambda1) / k
    m[1, 2] = -(c * lambda2**2) / k
    m[2] = (-a * lambda1, -a, -lambda2)
    return np.linalg.eigvals(m)


HSMC_KEYS = ("lambda1", "lambda2", "lambda3", "a", "eta1", "eta2", "k1", "k2", "boundary_layer", "mass_min", "mass_max", "max_pitch")


@register("hsmc")
class HSMCController(Controller):
    """Aggregated HSMC. Surfaces (errors e = measured - desired, integrated where the thesis' e_x
    and e_theta are positions of velocity-level setpoints):

        s1 = lambda1 alpha + alpha_dot
        s2 = lambda2 e_x + e_x_dot,     e_x_dot = v - v_d
        S  = a s1 + s2
        s3 = lambda3 e_th + e_th_dot,   e_th_dot = theta_dot - theta_dot_d

    u = u_eq1 + u_eq2 + u_sw with u_eq1 = -(lambda1 alpha_dot + f1)/b1, u_eq2 = -(lambda2 e_x_dot +
    f2 - v_d_dot)/b2 and eq. (102) for u_sw, which makes dS/dt = -k1 S - eta1 sat(S/width);
    phi = -(lambda3 e_th_dot + f3 - theta_ddot_d)/b3 - k2 sat(s3/width)/b3. With
    ``boundary_layer`` = 0 the switch is the thesis' sign(); > 0 replaces it by sat(s/width).
    """

    def __init__(self, gains, robot, dt, torque_limit) -> None:
        super().__init__(gains, robot, dt, torque_limit)
        missing = [k for k in HSMC_KEYS if k not in gains]
        if missing:
            raise ControllerError(f"hsmc: missing gains {missing}")
        self.g = {k: float(gains[k]) for k in HSMC_KEYS}
        lo, hi = robot.with_(m=self.g["mass_min"]), robot.with_(m=self.g["mass_max"])
        self.b_bounds = tuple(sorted((affine_terms(lo, 0, 0, 0, 0)[1], affine_terms(hi, 0, 0, 0, 0)[1])))
        self.reset()

    def reset(self) -> None:
        self.e_x = 0.0
        self.e_th = 0.0
        self.v_d_prev: float | None = None
        self.r_d_prev: float | None = None

    def _sw(self, s: float) -> float:
        w = self.g["boundary_layer"]
        if w > 0:
            return max(-1.0, min(1.0, s / w))
        return math.copysign(1.0, s) if s != 0 else 0.0

    def compute(self, meas: Measurement, ref: Reference) -> tuple[float, float]:
        g, dt = self.g, self.dt
        f1, b1, f2, b2, f3, b3 = affine_terms(self.robot, meas.pitch, meas.v, meas.pitch_rate, meas.yaw_rate)
        vd_dot = 0.0 if self.v_d_prev is None else (ref.v - self.v_d_prev) / dt
        rd_dot = 0.0 if self.r_d_prev is None else (ref.yaw_rate - self.r_d_prev) / dt
        self.v_d_prev, self.r_d_prev = ref.v, ref.yaw_rate
        ex_dot = meas.v - ref.v
        eth_dot = meas.yaw_rate - ref.yaw_rate
        self.e_x = max(-5.0, min(5.0, self.e_x + ex_dot * dt))
        self.e_th = max(-5.0, min(5.0, self.e_th + eth_dot * dt))
        s1 = g["lambda1"] * meas.pitch + meas.pitch_rate
        s2 = g["lambda2"] * self.e_x + ex_dot
        big_s = g["a"] * s1 + s2
        s3 = g["lambda3"] * self.e_th + eth_dot
        u_eq1 = -(g["lambda1"] * meas.pitch_rate + f1) / b1
        u_eq2 = -(g["lambda2"] * ex_dot + f2 - vd_dot) / b2
        den = g["a"] * b1 + b2
        u_sw = -(g["a"] * b1 * u_eq2 + b2 * u_eq1 + g["k1"] * big_s + g["eta1"] * self._sw(big_s)) / den
        u = u_eq1 + u_eq2 + u_sw
        phi = -(g["lambda3"] * eth_dot + f3 - rd_dot) / b3 - g["k2"] * self._sw(s3) / b3
        return self.split(u, phi)


@register("lqr")
class LQRController(Controller):
    """LQR on the upright linearization of the nominal model (scipy's continuous-time Riccati
    solver, discretized by the control period), tracking cmd_vel: the forward channel has the
    state (v - v_d, alpha, alpha_dot, integral of the speed error), the yaw channel (theta_dot -
    theta_dot_d, its integral)."""

    KEYS = ("q_v", "q_alpha", "q_alpha_dot", "q_int_v", "r_u", "q_yaw_rate", "q_int_yaw", "r_phi")

    def __init__(self, gains, robot, dt, torque_limit) -> None:
        super().__init__(gains, robot, dt, torque_limit)
        import scipy.linalg as sl

        from twbr_ros.model.dynamics import TWBRModel

        missing = [k for k in self.KEYS if k not in gains]
        if missing:
            raise ControllerError(f"lqr: missing gains {missing}")
        g = {k: float(gains[k]) for k in self.KEYS}
        a4, b4 = TWBRModel(params=robot).upright_linearization()
        # forward channel: z = (v, alpha, alpha_dot, int e_v), input u with tau_L = tau_R = u/2
        a = np.zeros((4, 4))
        a[:3, :3] = a4[:3, :3]
        a[3, 0] = 1.0
        b = np.zeros((4, 1))
        b[:3, 0] = (b4[:3, 0] + b4[:3, 1]) / 2
        q = np.diag([g["q_v"], g["q_alpha"], g["q_alpha_dot"], g["q_int_v"]])
        ad, bd = self._discretize(a, b, dt)
        p = sl.solve_discrete_are(ad, bd, q * dt, np.array([[g["r_u"] * dt]]))
        self.k_fwd = np.linalg.solve(np.array([[g["r_u"] * dt]]) + bd.T @ p @ bd, bd.T @ p @ ad)[0]
        # yaw channel: z = (theta_dot, int e_r), input phi
        a2 = np.array([[a4[3, 3], 0.0], [1.0, 0.0]])
        b_phi = (b4[3, 1] - b4[3, 0]) / robot.d  # theta_ddot per unit phi
        b2 = np.array([[b_phi], [0.0]])
        ad2, bd2 = self._discretize(a2, b2, dt)
        q2 = np.diag([g["q_yaw_rate"], g["q_int_yaw"]])
        p2 = sl.solve_discrete_are(ad2, bd2, q2 * dt, np.array([[g["r_phi"] * dt]]))
        self.k_yaw = np.linalg.solve(np.array([[g["r_phi"] * dt]]) + bd2.T @ p2 @ bd2, bd2.T @ p2 @ ad2)[0]
        self.reset()

    @staticmethod
    def _discretize(a: np.ndarray, b: np.ndarray, dt: float) -> tuple[np.ndarray, np.ndarray]:
        import scipy.linalg as sl

        n, m = a.shape[0], b.shape[1]
        blk = np.zeros((n + m, n + m))
        blk[:n, :n], blk[:n, n:] = a * dt, b * dt
        e = sl.expm(blk)
        return e[:n, :n], e[:n, n:]

    def reset(self) -> None:
        self.int_v = 0.0
        self.int_r = 0.0

    def compute(self, meas: Measurement, ref: Reference) -> tuple[float, float]:
        ev = meas.v - ref.v
        er = meas.yaw_rate - ref.yaw_rate
        self.int_v = max(-2.0, min(2.0, self.int_v + ev * self.dt))
        self.int_r = max(-2.0, min(2.0, self.int_r + er * self.dt))
        u = -float(self.k_fwd @ np.array([ev, meas.pitch, meas.pitch_rate, self.int_v]))
        phi = -float(self.k_yaw @ np.array([er, self.int_r]))
        return self.split(u, phi)


@register("hsmc_adaptive")
class AdaptiveHSMCController(HSMCController):
    """HSMC with a bounded, time-varying switching gain (the thesis' future work): eta1 grows with
    a sustained sliding error and relaxes back when it is gone,

        d(eta)/dt = gamma |S| - sigma (eta - eta1),   eta1 <= eta <= eta_max,

    so eta stays at least the thesis' eta1, which keeps eq. (88)'s reaching condition satisfied,
    and grows only while a persistent disturbance (a ramp) holds S away from zero."""

    def __init__(self, gains, robot, dt, torque_limit) -> None:
        extra = ("gamma", "sigma", "eta_max")
        missing = [k for k in extra if k not in gains]
        if missing:
            raise ControllerError(f"hsmc_adaptive: missing gains {missing}")
        self.gamma, self.sigma, self.eta_max = (float(gains[k]) for k in extra)
        super().__init__(gains, robot, dt, torque_limit)

    def reset(self) -> None:
        super().reset()
        self.eta = self.g["eta1"] if hasattr(self, "g") else 0.0

    def compute(self, meas: Measurement, ref: Reference) -> tuple[float, float]:
        g = self.g
        s = g["a"] * (g["lambda1"] * meas.pitch + meas.pitch_rate) + (g["lambda2"] * self.e_x + (meas.v - ref.v))
        self.eta += (self.gamma * abs(s) - self.sigma * (self.eta - g["eta1"])) * self.dt
        self.eta = min(max(self.eta, g["eta1"]), self.eta_max)
        base = g["eta1"]
        g["eta1"] = self.eta
        try:
            return super().compute(meas, ref)
        finally:
            g["eta1"] = base
