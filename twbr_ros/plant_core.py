"""The simulated robot as hardware sees it: the model plus sensors and command checks (no rclpy).

:class:`PlantSim` turns the model state into what a real TWBR publishes (an IMU's body-frame rates
and specific force, motor encoders that measure the wheel relative to the body) and holds the
rules a driver applies to incoming commands (:func:`parse_joint_command`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple, Sequence

import numpy as np

from twbr_ros.model import _generated as gen
from twbr_ros.model.dynamics import StateIndex as S
from twbr_ros.model.dynamics import TWBRModel, Wrench, ZERO_WRENCH, initial_state, saturate, wheel_speeds
from twbr_ros.model.params import RobotParams

JOINT_NAMES = ("left_wheel_joint", "right_wheel_joint")


class RejectedInput(ValueError):
    """An input message that must not reach the integrator; ``str()`` says why."""


def parse_joint_command(
    names: Sequence[str],
    effort: Sequence[float],
    position: Sequence[float] = (),
    velocity: Sequence[float] = (),
    joints: Sequence[str] = JOINT_NAMES,
) -> tuple[float, float]:
    """Wheel torques (left, right) [N m] from a JointState command, or :class:`RejectedInput`.

    A command must name each wheel joint exactly once and nothing else, carry one finite effort
    per name, and (where given) as many positions and velocities as names.
    """
    names = list(names)
    if len(effort) == 0:
        raise RejectedInput("no effort")
    if len(names) != len(effort):
        raise RejectedInput(f"{len(names)} names but {len(effort)} efforts")
    for label, arr in (("positions", position), ("velocities", velocity)):
        if len(arr) not in (0, len(names)):
            raise RejectedInput(f"{len(names)} names but {len(arr)} {label}")
    unknown = [n for n in names if n not in joints]
    if unknown:
        raise RejectedInput(f"unknown joint name(s) {unknown} (expected {list(joints)})")
    if len(set(names)) != len(names):
        raise RejectedInput(f"duplicate joint names {names}")
    missing = [j for j in joints if j not in names]
    if missing:
        raise RejectedInput(f"missing joint(s) {missing}")
    values = [float(effort[names.index(j)]) for j in joints]
    if not all(math.isfinite(x) for x in values):
        raise RejectedInput(f"non-finite effort {values}")
    return values[0], values[1]


def parse_wheel_velocities(names: Sequence[str], velocity: Sequence[float], joints: Sequence[str] = JOINT_NAMES) -> tuple[float, float]:
    """Encoder rates (left, right) [rad/s] from a joint_states message, or :class:`RejectedInput`."""
    names = list(names)
    if len(velocity) != len(names) or any(j not in names for j in joints):
        raise RejectedInput(f"need velocities for {list(joints)}, got names {names} and {len(velocity)} velocities")
    vel = tuple(float(velocity[names.index(j)]) for j in joints)
    if not all(math.isfinite(v) for v in vel):
        raise RejectedInput(f"non-finite wheel velocity {list(vel)}")
    return vel[0], vel[1]


def wrench_to_world(
    frame: str, force: Sequence[float], moment: Sequence[float], alpha: float, theta: float
) -> tuple[np.ndarray, np.ndarray]:
    """Rotate a wrench given in ``frame`` into world axes.

    ``base_link`` is the body frame (pitched and yawed), ``base_footprint`` the heading frame (x
    along the heading, horizontal; z up), ``odom``/``world``/``map`` the world frame. An empty frame
    means ``base_footprint``: the thesis' pushes act horizontally along the heading.
    """
    f = np.asarray(force, dtype=float)
    m = np.asarray(moment, dtype=float)
    if not (np.all(np.isfinite(f)) and np.all(np.isfinite(m))):
        raise RejectedInput("non-finite wrench")
    frame = frame.lstrip("/")
    cz, sz = math.cos(theta), math.sin(theta)
    rz = np.array([[cz, -sz, 0.0], [sz, cz, 0.0], [0.0, 0.0, 1.0]])
    if frame in ("odom", "world", "map"):
        rot = np.eye(3)
    elif frame in ("", "base_footprint"):
        rot = rz
    elif frame == "base_link":
        ca, sa = math.cos(alpha), math.sin(alpha)
        rot = rz @ np.array([[ca, 0.0, sa], [0.0, 1.0, 0.0], [-sa, 0.0, ca]])
    else:
        raise RejectedInput(f"unknown wrench frame {frame!r} (base_link, base_footprint, odom)")
    return rot @ f, rot @ m


def body_rotation(alpha: float, theta: float) -> np.ndarray:
    """World-from-body rotation Rz(theta) Ry(alpha)."""
    ca, sa, cz, sz = math.cos(alpha), math.sin(alpha), math.cos(theta), math.sin(theta)
    return np.array([[cz * ca, -sz, cz * sa], [sz * ca, cz, sz * sa], [-sa, 0.0, ca]])


def quaternion_yaw_pitch(theta: float, alpha: float) -> tuple[float, float, float, float]:
    """(x, y, z, w) of Rz(theta) Ry(alpha): roll 0, pitch alpha, yaw theta."""
    ch, sh = math.cos(theta / 2), math.sin(theta / 2)
    ca, sa = math.cos(alpha / 2), math.sin(alpha / 2)
    return (-sh * sa, ch * sa, sh * ca, ch * ca)


class ImuReading(NamedTuple):
    orientation: tuple[float, float, float, float]  # x, y, z, w
    angular_velocity: tuple[float, float, float]  # body frame [rad/s]
    linear_acceleration: tuple[float, float, float]  # specific force, body frame [m/s^2]


class JointReading(NamedTuple):
    position: tuple[float, float]  # wheel relative to body [rad] (left, right)
    velocity: tuple[float, float]  # [rad/s]
    effort: tuple[float, float]  # applied torque [N m]


@dataclass
class PlantConfig:
    """Everything that defines a simulated robot run (SI units)."""

    params: RobotParams = field(default_factory=RobotParams)
    model: str = "nonlinear"
    physics_rate: float = 2000.0
    torque_limit: float = 50.0
    initial_pitch: float = 0.0
    initial_x: float = 0.0
    initial_y: float = 0.0
    initial_yaw: float = 0.0
    imu_height: float = 0.0
    gyro_noise: float = 0.0
    accel_noise: float = 0.0
    orientation_noise: float = 0.0
    fall_limit: float = 1.0
    seed: int = 0


class PlantSim:
    """The robot: state, held inputs and sensor models."""

    def __init__(self, config: PlantConfig) -> None:
        self.config = config
        self.model = TWBRModel(
            params=config.params,
            model=config.model,
            physics_dt=1.0 / config.physics_rate,
            torque_limit=config.torque_limit,
        )
        self.state = initial_state(config.initial_pitch, config.initial_x, config.initial_y, config.initial_yaw)
        self.applied = (0.0, 0.0)
        self.wrench = ZERO_WRENCH
        self.time = 0.0
        self.fall_time: float | None = None
        self._rng = np.random.default_rng(config.seed)
        self._p = config.params.as_tuple()

    @property
    def fallen(self) -> bool:
        return self.fall_time is not None

    def set_wrench(self, frame: str, force: Sequence[float], moment: Sequence[float]) -> None:
        """Hold a disturbance wrench (see :func:`wrench_to_world`) applied at the axle midpoint."""
        f, m = wrench_to_world(frame, force, moment, self.state[S.ALPHA], self.state[S.THETA])
        self.wrench = Wrench(tuple(f), tuple(m), 0.0)

    def step(self, duration: float, tau_l: float, tau_r: float) -> None:
        """Advance ``duration`` seconds with the wheel torques and the wrench held."""
        lim = self.config.torque_limit
        self.applied = (saturate(tau_l, lim), saturate(tau_r, lim))
        self.state = self.model.step(self.state, duration, self.applied[0], self.applied[1], self.wrench)
        self.time += duration
        if self.fall_time is None and abs(self.state[S.ALPHA]) > self.config.fall_limit:
            self.fall_time = self.time

    def imu(self) -> ImuReading:
        """An IMU at height ``imu_height`` on the body axis, axes aligned with ``base_link``."""
        s = self.state
        al, th, v, ad, td = s[S.ALPHA], s[S.THETA], s[S.V], s[S.ALPHA_DOT], s[S.THETA_DOT]
        d = self.model.derivative(s, self.applied[0], self.applied[1], self.wrench)
        acc = gen.point_accel_world(
            al, th, v, ad, td, d[S.V], d[S.ALPHA_DOT], d[S.THETA_DOT], self.config.imu_height, self._p
        )
        f_world = np.array(acc) + np.array([0.0, 0.0, self.config.params.g])
        f_body = body_rotation(al, th).T @ f_world
        gyro = np.array([-td * math.sin(al), ad, td * math.cos(al)])
        c = self.config
        if c.gyro_noise > 0:
            gyro = gyro + self._rng.normal(0.0, c.gyro_noise, 3)
        if c.accel_noise > 0:
            f_body = f_body + self._rng.normal(0.0, c.accel_noise, 3)
        a_m, t_m = al, th
        if c.orientation_noise > 0:
            a_m += self._rng.normal(0.0, c.orientation_noise)
            t_m += self._rng.normal(0.0, c.orientation_noise)
        return ImuReading(quaternion_yaw_pitch(t_m, a_m), tuple(gyro.tolist()), tuple(f_body.tolist()))

    def joints(self) -> JointReading:
        """Encoders on the motor shafts: wheel angle and rate relative to the body."""
        s = self.state
        wl, wr = wheel_speeds(s[S.V], s[S.THETA_DOT], self.config.params)
        return JointReading(
            (s[S.GAMMA_L] - s[S.ALPHA], s[S.GAMMA_R] - s[S.ALPHA]),
            (wl - s[S.ALPHA_DOT], wr - s[S.ALPHA_DOT]),
            self.applied,
        )

    def ground_truth(self) -> tuple[tuple[float, float, float], tuple[float, float, float, float], tuple[float, ...], tuple[float, ...]]:
        """True ``base_link`` pose in ``odom`` (position, quaternion xyzw) and twist in ``base_link``
        axes (linear, angular), as nav_msgs/Odometry expects."""
        s = self.state
        al, th, v, ad, td = s[S.ALPHA], s[S.THETA], s[S.V], s[S.ALPHA_DOT], s[S.THETA_DOT]
        pos = (float(s[S.X]), float(s[S.Y]), self.config.params.r)
        quat = quaternion_yaw_pitch(th, al)
        lin = (v * math.cos(al), 0.0, v * math.sin(al))
        ang = (-td * math.sin(al), ad, td * math.cos(al))
        return pos, quat, lin, ang
