"""What a controller can know from ``imu`` and ``joint_states`` alone (no rclpy)."""

from __future__ import annotations

import math
from typing import NamedTuple, Sequence

from twbr_ros.metrics import yaw_pitch_from_quaternion


class Measurement(NamedTuple):
    """Body state estimated from the sensors (SI units)."""

    t: float  # sample time [s]
    pitch: float  # [rad], > 0 forward
    pitch_rate: float  # [rad/s]
    yaw: float  # [rad] (from the IMU orientation)
    yaw_rate: float  # [rad/s] about the world z axis
    v: float  # forward speed of the axle [m/s]
    wheel_rate_l: float  # absolute wheel rates [rad/s]
    wheel_rate_r: float


def measure(
    t: float,
    orientation: Sequence[float],
    angular_velocity: Sequence[float],
    encoder_velocity: Sequence[float],
    wheel_radius: float,
) -> Measurement:
    """Combine an IMU reading (orientation xyzw, body-frame gyro) with the wheel encoders' rates
    relative to the body into the controller's measurement."""
    yaw, pitch = yaw_pitch_from_quaternion(*orientation)
    wx, wy, wz = angular_velocity
    yaw_rate = -wx * math.sin(pitch) + wz * math.cos(pitch)
    gl = encoder_velocity[0] + wy  # encoder reads the wheel relative to the body
    gr = encoder_velocity[1] + wy
    v = wheel_radius * (gl + gr) / 2
    return Measurement(t, pitch, wy, yaw, yaw_rate, v, gl, gr)
