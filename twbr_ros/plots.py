"""Thesis-style figures of a run (no rclpy): pitch, tracking errors and the XY path."""

from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np

from twbr_ros.metrics import Commands, Trajectory, _held


def plot_run(
    traj: Trajectory,
    path: Path,
    cmds: Commands | None = None,
    target: Callable[[float], tuple[float, float]] | None = None,
    title: str = "",
) -> Path:
    """Write a 4-panel PNG: XY path (start, target), pitch, forward-speed and yaw-rate errors."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    t = traj.t - traj.t[0]
    fig, ax = plt.subplots(2, 2, figsize=(11, 8))
    a = ax[0, 0]
    a.plot(traj.x, traj.y, label="path")
    a.plot(traj.x[0], traj.y[0], "go", label="start")
    if target is not None:
        tx, ty = np.array([target(ti) for ti in t]).T
        if np.ptp(tx) + np.ptp(ty) > 1e-9:
            a.plot(tx, ty, "r--", lw=1, label="target")
        a.plot(tx[-1], ty[-1], "r*", ms=12, label="target (end)")
    a.set_xlabel("x [m]")
    a.set_ylabel("y [m]")
    a.axis("equal")
    a.legend()
    a.set_title("XY path")
    ax[0, 1].plot(t, traj.pitch)
    ax[0, 1].set_ylabel("pitch [rad]")
    ax[0, 1].set_title("pitch")
    if cmds is not None and len(cmds.t):
        ct = cmds.t - traj.t[0]
        ax[1, 0].plot(t, _held(ct, cmds.v, t) - traj.v)
        ax[1, 1].plot(t, _held(ct, cmds.yaw_rate, t) - traj.yaw_rate)
    ax[1, 0].set_ylabel("speed error [m/s]")
    ax[1, 0].set_title("forward-speed error")
    ax[1, 1].set_ylabel("yaw-rate error [rad/s]")
    ax[1, 1].set_title("yaw-rate error")
    for a in (ax[0, 1], ax[1, 0], ax[1, 1]):
        a.set_xlabel("t [s]")
        a.grid(True, alpha=0.3)
    if title:
        fig.suptitle(title)
    fig.tight_layout()
    path = Path(path)
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def plot_compare(runs: list[tuple[str, "object"]], path: Path) -> Path:
    """Overlay several runs (``(label, RunData)``): XY paths and pitch."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(1, 2, figsize=(11, 4.5))
    for label, run in runs:
        tr = run.traj
        ax[0].plot(tr.x, tr.y, label=label)
        ax[1].plot(tr.t - tr.t[0], tr.pitch, label=label)
    ax[0].set_xlabel("x [m]")
    ax[0].set_ylabel("y [m]")
    ax[0].axis("equal")
    ax[1].set_xlabel("t [s]")
    ax[1].set_ylabel("pitch [rad]")
    ax[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return Path(path)
