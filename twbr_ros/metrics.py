"""Run metrics computed from recorded samples (no rclpy): the one implementation behind the
scenario runner's summary (and, once bags land, ``twbr analyze``)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Sequence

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
        if len(a):  # a sample re-sent at lockstep start-up appears twice: keep one per stamp
            a = a[np.append(np.diff(a[:, 0]) != 0, True)]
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
        "max_abs_pitch": float(np.max(np.abs(traj.pitch[: i + 1]))),
        "rolled": float(traj.x[i] - traj.x[0]),
        "final_speed": float(traj.v[i]),
        "samples": int(len(traj.t)),
    }


@dataclass(frozen=True)
class Commands:
    """Setpoints the controller was given: (t, v, yaw_rate) rows."""

    t: np.ndarray
    v: np.ndarray
    yaw_rate: np.ndarray

    @classmethod
    def from_samples(cls, samples: Sequence[Sequence[float]]) -> "Commands":
        a = np.asarray(samples, dtype=float).reshape(-1, 3)
        a = a[np.argsort(a[:, 0], kind="stable")]
        if len(a):  # a re-sent sample is answered twice: keep one setpoint per stamp (the last)
            last = np.append(np.diff(a[:, 0]) != 0, True)
            a = a[last]
        return cls(a[:, 0], a[:, 1], a[:, 2])


def _held(cmd_t: np.ndarray, cmd_val: np.ndarray, t: np.ndarray) -> np.ndarray:
    """Zero-order hold of a setpoint series sampled at ``t`` (0 before the first setpoint)."""
    idx = np.searchsorted(cmd_t, t, side="right") - 1
    out = np.where(idx >= 0, cmd_val[np.clip(idx, 0, None)], 0.0) if len(cmd_t) else np.zeros_like(t)
    return out


def summarize_run(
    traj: Trajectory,
    cmds: Commands | None = None,
    target: Callable[[float], tuple[float, float]] | None = None,
    tolerance: float = 0.25,
    fall_limit: float = 1.0,
    duration: float | None = None,
) -> dict[str, Any]:
    """The scenario summary: reached, time to reach, final distance, max |pitch|, RMS tracking
    errors of forward speed and yaw rate against the setpoints, fell."""
    if len(traj.t) == 0:
        raise ValueError("no ground-truth samples")
    t0 = traj.t[0]
    keep = traj.t - t0 <= (duration if duration is not None else math.inf) + 1e-9
    t, x, y, pitch = traj.t[keep], traj.x[keep], traj.y[keep], traj.pitch[keep]
    out: dict[str, Any] = {}
    fallen = np.abs(pitch) > fall_limit
    out["fell"] = bool(fallen.any())
    out["fall_time"] = float(t[int(np.argmax(fallen))] - t0) if fallen.any() else None
    out["max_abs_pitch"] = float(np.max(np.abs(pitch)))
    if target is not None:
        tx, ty = np.array([target(ti - t0) for ti in t]).T
        dist = np.hypot(tx - x, ty - y)
        hit = dist <= tolerance
        out["reached"] = bool(hit.any())
        out["time_to_reach"] = float(t[int(np.argmax(hit))] - t0) if hit.any() else None
        out["final_distance"] = float(dist[-1])
        out["min_distance"] = float(dist.min())
    if cmds is not None and len(cmds.t):
        v_ref = _held(cmds.t, cmds.v, t)
        r_ref = _held(cmds.t, cmds.yaw_rate, t)
        active = t >= cmds.t[0]
        ev = (v_ref - traj.v[keep])[active]
        er = (r_ref - traj.yaw_rate[keep])[active]
        out["rms_speed_error"] = float(np.sqrt(np.mean(ev**2))) if ev.size else None
        out["rms_yaw_rate_error"] = float(np.sqrt(np.mean(er**2))) if er.size else None
    out["sim_time"] = float(t[-1] - t0)
    out["samples"] = int(len(t))
    return out


def disturbance_metrics(traj: Trajectory, force: np.ndarray, fall_limit: float = 1.0, settle_band: float = 0.02) -> dict[str, Any]:
    """What the pushes did: for each pulse (a force onset after zero), its magnitude, whether the
    robot was still up when the next one came (rejected), and how long |pitch| took to return
    within ``settle_band`` for good; plus the force at the moment of a fall."""
    out: dict[str, Any] = {}
    if len(force) == 0 or len(traj.t) == 0:
        return out
    t0 = traj.t[0]
    ft, fv = force[:, 0], force[:, 1]
    fallen = np.abs(traj.pitch) > fall_limit
    fall_t = traj.t[int(np.argmax(fallen))] if fallen.any() else math.inf
    out["force_at_fall"] = float(fv[max(0, int(np.searchsorted(ft, fall_t)) - 1)]) if fallen.any() else None
    out["max_abs_force"] = float(np.max(np.abs(fv)))
    nz = fv != 0
    onsets = np.flatnonzero(nz & ~np.concatenate([[False], nz[:-1]]))
    pulses = []
    for j, i in enumerate(onsets):
        start = ft[i]
        end_i = i
        while end_i + 1 < len(fv) and fv[end_i + 1] != 0:
            end_i += 1
        nxt = ft[onsets[j + 1]] if j + 1 < len(onsets) else traj.t[-1]
        if j + 1 == len(onsets) and nxt - start < 0.5:
            continue  # the run ends before this pulse could be judged
        window = (traj.t >= ft[end_i]) & (traj.t < nxt)
        out_band = window & (np.abs(traj.pitch) > settle_band)
        settle = float(traj.t[np.flatnonzero(out_band)[-1]] - start) if out_band.any() else 0.0
        pulses.append({"t": float(start - t0), "force": float(fv[i]), "rejected": bool(fall_t >= nxt), "settling_time": settle if fall_t >= nxt else None})
    if len(onsets) > 1:  # a pulse train
        out["pulses"] = pulses
        rejected = [abs(p["force"]) for p in pulses if p["rejected"]]
        out["largest_rejected"] = max(rejected) if rejected else 0.0
        settles = [p["settling_time"] for p in pulses if p["settling_time"] is not None]
        out["max_settling_time"] = max(settles) if settles else None
    return out
