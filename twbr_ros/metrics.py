"""Run metrics computed from recorded samples (no rclpy): the one implementation behind the
scenario runner's summary (and, once bags land, ``twbr analyze``)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Sequence

import numpy as np


def yaw_pitch_from_quaternion(x: float, y: float, z: float, w: float) -> tuple[float, float]:
    """(yaw, pitch) of a ZYX (yaw-pitch-roll) quaternion."""
    sp = max(-1.0, min(1.0, 2.0 * (w * y - z * x)))
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z)), math.asin(sp)


def odom_sample(t: float, pos: Sequence[float], quat: Sequence[float], lin: Sequence[float], ang: Sequence[float]) -> tuple[float, ...]:
    """(t, x, y, yaw, pitch, v, yaw_rate) from an Odometry whose twist is in the pitched body frame."""
    yaw, pitch = yaw_pitch_from_quaternion(*quat)
    ca, sa = math.cos(pitch), math.sin(pitch)
    v = lin[0] * ca + lin[2] * sa
    yaw_rate = -ang[0] * sa + ang[2] * ca
    return (t, pos[0], pos[1], yaw, pitch, v, yaw_rate)


@dataclass(frozen=True)
class Trajectory:
    """Ground-truth samples as arrays (SI units)."""

    t: np.ndarray
    x: np.ndarray
    y: np.ndarray
    yaw: np.ndarray
    pitch: np.ndarray
    v: np.ndarray
    yaw_rate: np.ndarray

    @classmethod
    def from_samples(cls, samples: Sequence[Sequence[float]]) -> "Trajectory":
        a = np.asarray(samples, dtype=float).reshape(-1, 7)
        order = np.argsort(a[:, 0], kind="stable")
        a = a[order]
        return cls(*(a[:, i] for i in range(7)))


def summarize_fall(traj: Trajectory, fall_limit: float = 1.0) -> dict[str, Any]:
    """What happened to an uncontrolled robot: whether, when and which way it fell, how far it rolled."""
    if len(traj.t) == 0:
        raise ValueError("no ground-truth samples")
    fallen = np.abs(traj.pitch) > fall_limit
    i = int(np.argmax(fallen)) if fallen.any() else len(traj.t) - 1
    return {
        "fell": bool(fallen.any()),
        "fall_time": float(traj.t[i]) if fallen.any() else None,
        "fall_direction": ("forward" if traj.pitch[i] > 0 else "backward") if fallen.any() else None,
        "pitch_at_end": float(traj.pitch[i]),
        "rolled": float(traj.x[i] - traj.x[0]),
        "samples": int(len(traj.t)),
    }
