"""Artificial potential field planner core (thesis chapter 3, DESIGN §4); no rclpy.

The attractive field is paraboloidal within ``rho`` of the goal and conical outside, with
``k1 = k2 / rho`` so the velocity field (its negative gradient, eq. 58) is continuous at ``rho``
(the thesis' eq. 57 states the condition for the potential; the velocity is what the robot
tracks). The forward-speed setpoint is the field's magnitude (eq. 60), the desired yaw its
direction (eq. 61) wound continuously past +-pi (eqs. 62-63), and the yaw-rate setpoint comes
from the yaw error through the same piecewise shape with its own ``rho``, ``k1``, ``k2``.

The thesis' soft landing (paraboloidal within rho = 0.5 m) asks for 2.25 m/s^2 to stop from
1.5 m/s, more than a balancing robot with |pitch| < 0.15 rad can brake (about g tan 0.12); the
speed is therefore also capped at sqrt(2 a d) (``brake_decel`` a, 0 turns it off), so the robot
arrives slowly enough to stop within the goal tolerance.

Obstacles add Khatib's repulsive field inside their influence distance plus a tangential
(vortex) component of the same magnitude: where attraction and repulsion cancel (the classic
local-minimum trap of thesis §1.5.2, an obstacle straight between robot and goal) the tangential
part still moves the robot around the obstacle, always turning the same way.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple, Sequence


class Obstacle(NamedTuple):
    x: float
    y: float
    radius: float


def piecewise_field(error: float, rho: float, k2: float) -> float:
    """Paraboloidal (linear, slope k2/rho) within rho, conical (magnitude k2) outside."""
    if abs(error) <= rho:
        return (k2 / rho) * error
    return math.copysign(k2, error)


@dataclass
class APFConfig:
    rho_x: float = 0.5  # [m]
    k2_x: float = 1.5  # [m/s] max forward speed
    rho_theta: float = 5 * math.pi / 180  # [rad]
    k2_theta: float = math.pi / 4  # [rad/s] max yaw rate
    obstacles: Sequence[Obstacle] = ()
    influence: float = 1.0  # [m] repulsion acts within this distance of an obstacle's surface
    k_rep: float = 1.0  # repulsive gain
    vortex: bool = True  # tangential field around obstacles (local-minimum remedy)
    goal_tolerance: float = 0.25  # [m] "goal reached": stop
    release_distance: float = 1.0  # [m] drive again once this far from a reached goal
    align_speed: bool = False  # scale forward speed by max(cos(yaw error), 0)
    brake_decel: float = 0.5  # [m/s^2] cap speed at sqrt(2 a d) so the robot can stop at the goal; 0 = off

    @property
    def k1_x(self) -> float:
        return self.k2_x / self.rho_x

    @property
    def k1_theta(self) -> float:
        return self.k2_theta / self.rho_theta


def attractive(ex: float, ey: float, cfg: APFConfig) -> tuple[float, float]:
    """Eq. 58: the attractive velocity field for the position error (goal - robot)."""
    d = math.hypot(ex, ey)
    if d <= cfg.rho_x:
        return cfg.k1_x * ex, cfg.k1_x * ey
    return cfg.k2_x * ex / d, cfg.k2_x * ey / d


def repulsive(x: float, y: float, cfg: APFConfig) -> tuple[float, float]:
    """Sum of the obstacles' repulsive (and vortex) fields at (x, y)."""
    fx = fy = 0.0
    for ob in cfg.obstacles:
        dx, dy = x - ob.x, y - ob.y
        dc = math.hypot(dx, dy)
        d = max(dc - ob.radius, 1e-3)
        if d >= cfg.influence or dc == 0.0:
            continue
        mag = cfg.k_rep * (1.0 / d - 1.0 / cfg.influence) / (d * d)
        nx, ny = dx / dc, dy / dc
        fx += mag * nx
        fy += mag * ny
        if cfg.vortex:
            fx += -mag * ny  # rotate the normal by +90 deg: circulate counter-clockwise
            fy += mag * nx
    return fx, fy


class Setpoint(NamedTuple):
    v: float  # forward speed [m/s]
    yaw_rate: float  # [rad/s]
    yaw_desired: float  # wound, continuous [rad]
    distance: float  # to the goal [m]
    reached: bool


@dataclass
class APFPlanner:
    """Stateful planner: it remembers the wound desired yaw and the robot's unwrapped yaw."""

    cfg: APFConfig = field(default_factory=APFConfig)
    _yaw_d: float | None = None
    _yaw: float | None = None
    _arrived: bool = False

    def reset(self) -> None:
        self._yaw_d = None
        self._yaw = None
        self._arrived = False

    @staticmethod
    def _wind(prev: float | None, angle: float) -> float:
        """Continuous version of ``angle`` nearest ``prev`` (eqs. 62-63: add or subtract 2 pi)."""
        if prev is None:
            return angle
        return angle + 2 * math.pi * round((prev - angle) / (2 * math.pi))

    def update(self, x: float, y: float, yaw: float, gx: float, gy: float) -> Setpoint:
        """Setpoints for a robot at (x, y, yaw) and a goal at (gx, gy)."""
        self._yaw = self._wind(self._yaw, yaw)
        ex, ey = gx - x, gy - y
        dist = math.hypot(ex, ey)
        # Arrival: stop inside the tolerance and stay stopped until farther than release_distance.
        if dist <= self.cfg.goal_tolerance:
            self._arrived = True
        elif dist > self.cfg.release_distance:
            self._arrived = False
        if self._arrived:
            return Setpoint(0.0, 0.0, self._yaw_d if self._yaw_d is not None else self._yaw, dist, True)
        fx, fy = attractive(ex, ey, self.cfg)
        rx, ry = repulsive(x, y, self.cfg)
        fx, fy = fx + rx, fy + ry
        speed = min(math.hypot(fx, fy), self.cfg.k2_x)
        if self.cfg.brake_decel > 0:
            speed = min(speed, math.sqrt(2.0 * self.cfg.brake_decel * dist))
        if speed > 1e-9:
            self._yaw_d = self._wind(self._yaw_d, math.atan2(fy, fx))
        elif self._yaw_d is None:
            self._yaw_d = self._yaw
        e_yaw = self._yaw_d - self._yaw
        if self.cfg.align_speed:
            speed *= max(math.cos(e_yaw), 0.0)
        rate = piecewise_field(e_yaw, self.cfg.rho_theta, self.cfg.k2_theta)
        return Setpoint(speed, rate, self._yaw_d, dist, dist <= self.cfg.goal_tolerance)


def circle_target(t: float, cx: float, cy: float, radius: float, omega: float, phase: float = 0.0) -> tuple[float, float]:
    """A target moving counter-clockwise (omega > 0) on a circle: its position at time t."""
    a = phase + omega * t
    return cx + radius * math.cos(a), cy + radius * math.sin(a)
