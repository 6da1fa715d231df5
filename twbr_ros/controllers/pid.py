"""The thesis' three PID loops (Fig. 10): forward velocity -> pitch setpoint, pitch -> u, yaw
rate -> phi. Derivative on measurement, conditional-integration anti-windup, saturation."""

from __future__ import annotations

import math
from dataclasses import dataclass

from twbr_ros.controllers.base import Controller, ControllerError, Reference, register
from twbr_ros.estimation import Measurement


@dataclass
class PID:
    """One loop: ``out = kp e + ki integral(e) - kd d(measurement)/dt``, clipped to +-limit.

    The integrator stops growing while the output is saturated in the error's direction
    (conditional integration) and is clamped to what the output range can use.
    """

    kp: float
    ki: float
    kd: float
    limit: float = math.inf
    integral: float = 0.0

    def update(self, error: float, meas_rate: float, dt: float) -> float:
        p = self.kp * error
        d = -self.kd * meas_rate
        unsat = p + self.ki * self.integral + d
        saturated = abs(unsat) >= self.limit and math.copysign(1.0, unsat) == math.copysign(1.0, error)
        if not saturated:
            self.integral += error * dt
        if self.ki > 0 and math.isfinite(self.limit):
            cap = 2 * self.limit / self.ki
            self.integral = min(max(self.integral, -cap), cap)
        out = p + self.ki * self.integral + d
        return min(max(out, -self.limit), self.limit)

    def reset(self) -> None:
        self.integral = 0.0


GAIN_KEYS = ("pitch_kp", "pitch_ki", "pitch_kd", "velocity_kp", "velocity_ki", "velocity_kd", "yaw_kp", "yaw_ki", "yaw_kd", "max_pitch", "max_accel", "pitch_ref_tau")


@register("pid")
class PIDController(Controller):
    """Cascade: the velocity loop sets a pitch setpoint (lean forward to speed up), the pitch loop
    sets u (positive drives the wheels forward under a forward-leaning body), the yaw-rate loop
    sets phi."""

    def __init__(self, gains, robot, dt, torque_limit) -> None:
        super().__init__(gains, robot, dt, torque_limit)
        missing = [k for k in GAIN_KEYS if k not in gains]
        if missing:
            raise ControllerError(f"pid: missing gains {missing}")
        g = {k: float(gains[k]) for k in GAIN_KEYS}
        u_lim = 2 * torque_limit if torque_limit > 0 else math.inf
        self.pitch = PID(g["pitch_kp"], g["pitch_ki"], g["pitch_kd"], u_lim)
        self.velocity = PID(g["velocity_kp"], g["velocity_ki"], g["velocity_kd"], g["max_pitch"])
        phi_lim = robot.d * torque_limit if torque_limit > 0 else math.inf
        self.yaw = PID(g["yaw_kp"], g["yaw_ki"], g["yaw_kd"], phi_lim)
        self.max_accel = g["max_accel"]
        self.pitch_ref_tau = g["pitch_ref_tau"]
        self._v_prev: float | None = None
        self._yr_prev: float | None = None
        self._v_ref = 0.0
        self._pitch_ref = 0.0

    def reset(self) -> None:
        for loop in (self.pitch, self.velocity, self.yaw):
            loop.reset()
        self._v_prev = self._yr_prev = None
        self._v_ref = self._pitch_ref = 0.0

    def compute(self, meas: Measurement, ref: Reference) -> tuple[float, float]:
        dt = self.dt
        v_rate = 0.0 if self._v_prev is None else (meas.v - self._v_prev) / dt
        yr_rate = 0.0 if self._yr_prev is None else (meas.yaw_rate - self._yr_prev) / dt
        self._v_prev, self._yr_prev = meas.v, meas.yaw_rate
        step = self.max_accel * dt  # slew-limit the speed setpoint (as diff_drive_controller does)
        self._v_ref += min(max(ref.v - self._v_ref, -step), step)
        target = self.velocity.update(self._v_ref - meas.v, v_rate, dt)
        a = dt / (self.pitch_ref_tau + dt)  # first-order filter on the pitch setpoint
        self._pitch_ref += a * (target - self._pitch_ref)
        u = self.pitch.update(meas.pitch - self._pitch_ref, -meas.pitch_rate, dt)
        phi = self.yaw.update(ref.yaw_rate - meas.yaw_rate, yr_rate, dt)
        return self.split(u, phi)
