"""Wheel + IMU dead reckoning (no rclpy): only what ``joint_states`` and ``imu`` carry."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, Sequence

from twbr_ros.metrics import yaw_pitch_from_quaternion

YAW_SOURCES = ("gyro", "wheels", "imu_orientation")


class Pose2D(NamedTuple):
    t: float
    x: float
    y: float
    yaw: float  # unwrapped [rad]
    v: float
    yaw_rate: float


@dataclass
class DeadReckoning:
    """Integrates the axle's forward speed (absolute wheel rates = encoder rates + pitch rate) along
    the heading, the heading from ``yaw_source``: ``gyro`` (yaw rate from the body-frame gyro and
    the pitch), ``wheels`` (differential wheel speed) or ``imu_orientation`` (the IMU's yaw)."""

    wheel_radius: float
    wheel_separation: float
    yaw_source: str = "gyro"
    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0
    t: float | None = None
    v: float = 0.0
    yaw_rate: float = 0.0

    def __post_init__(self) -> None:
        if self.yaw_source not in YAW_SOURCES:
            raise ValueError(f"yaw_source must be one of {', '.join(YAW_SOURCES)}")

    def update(self, t: float, encoder_velocity: Sequence[float], orientation: Sequence[float], angular_velocity: Sequence[float]) -> Pose2D:
        imu_yaw, pitch = yaw_pitch_from_quaternion(*orientation)
        wx, wy, wz = angular_velocity
        gl, gr = encoder_velocity[0] + wy, encoder_velocity[1] + wy
        v = self.wheel_radius * (gl + gr) / 2
        if self.yaw_source == "wheels":
            yaw_rate = self.wheel_radius * (gr - gl) / self.wheel_separation
        else:
            yaw_rate = -wx * math.sin(pitch) + wz * math.cos(pitch)
        if self.t is None:
            if self.yaw_source == "imu_orientation":
                self.yaw = imu_yaw
        else:
            dt = t - self.t
            if dt > 0:
                if self.yaw_source == "imu_orientation":
                    new_yaw = imu_yaw + 2 * math.pi * round((self.yaw - imu_yaw) / (2 * math.pi))
                else:
                    new_yaw = self.yaw + 0.5 * (self.yaw_rate + yaw_rate) * dt
                mid = 0.5 * (self.yaw + new_yaw)
                ds = 0.5 * (self.v + v) * dt
                self.x += ds * math.cos(mid)
                self.y += ds * math.sin(mid)
                self.yaw = new_yaw
        self.t, self.v, self.yaw_rate = t, v, yaw_rate
        return Pose2D(t, self.x, self.y, self.yaw, v, yaw_rate)
