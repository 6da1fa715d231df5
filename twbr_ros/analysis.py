"""Run metrics from a bag alone (no rclpy): the code behind ``twbr analyze`` and the scenario
runner's summary."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable

import numpy as np

from twbr_ros.bag import BagError, deserialize, read_messages
from twbr_ros.metrics import Commands, Trajectory, disturbance_metrics, odom_sample, summarize_fall, summarize_run

TOPICS = {"/ground_truth/odom", "/cmd_vel", "/planner/target", "/odom", "/disturbance", "/diagnostics"}


def _t(stamp: Any) -> float:
    return stamp.sec + stamp.nanosec * 1e-9


@dataclass
class RunData:
    """Decoded series of one run."""

    traj: Trajectory
    cmds: Commands | None
    targets: np.ndarray  # (n, 3): t, x, y
    odom: np.ndarray  # (n, 3): t, x, y
    force: np.ndarray  # (n, 2): t, force along x
    fall_limit: float
    scenario: dict[str, str]

    def target_function(self) -> Callable[[float], tuple[float, float]] | None:
        """Zero-order hold of the planner's recorded target, time relative to the run start."""
        if not len(self.targets):
            return None
        t0 = self.traj.t[0]
        tt, tx, ty = self.targets[:, 0] - t0, self.targets[:, 1], self.targets[:, 2]

        def target(t: float) -> tuple[float, float]:
            i = max(0, int(np.searchsorted(tt, t, side="right")) - 1)
            return float(tx[i]), float(ty[i])

        return target


def load_run(path: str | Path) -> RunData:
    """Decode what the metrics need from a bag; raises :class:`BagError` with one line."""
    gt, cmds, targets, odom, force = [], [], [], [], []
    fall_limit = 1.0
    n = 0
    for m in read_messages(path, TOPICS):
        n += 1
        try:
            msg = deserialize(m.data, m.msgtype)
        except Exception as err:  # noqa: BLE001 - rosbags raises several kinds on bad CDR
            raise BagError(f"{path}: cannot decode {m.topic} ({m.msgtype}): {err}") from err
        if m.topic == "/ground_truth/odom":
            p, o, tw = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist
            gt.append(odom_sample(_t(msg.header.stamp), (p.x, p.y, p.z), (o.x, o.y, o.z, o.w), (tw.linear.x, tw.linear.y, tw.linear.z), (tw.angular.x, tw.angular.y, tw.angular.z)))
        elif m.topic == "/cmd_vel":
            if m.msgtype.endswith("TwistStamped"):
                cmds.append((_t(msg.header.stamp), msg.twist.linear.x, msg.twist.angular.z))
            else:
                cmds.append((m.log_time * 1e-9, msg.linear.x, msg.angular.z))
        elif m.topic == "/planner/target":
            targets.append((_t(msg.header.stamp), msg.point.x, msg.point.y))
        elif m.topic == "/odom":
            odom.append((_t(msg.header.stamp), msg.pose.pose.position.x, msg.pose.pose.position.y))
        elif m.topic == "/disturbance":
            force.append((_t(msg.header.stamp), msg.wrench.force.x))
    if not gt:
        raise BagError(f"{path}: no /ground_truth/odom messages: not a twbr run ({n} messages read)")
    def arr(rows: list, cols: int) -> np.ndarray:
        a = np.asarray(rows, dtype=float).reshape(-1, cols)
        return a[np.argsort(a[:, 0], kind="stable")] if len(a) else a

    return RunData(
        Trajectory.from_samples(gt), Commands.from_samples(cmds) if cmds else None, arr(targets, 3), arr(odom, 3), arr(force, 2),
        fall_limit, {},
    )


def analyze(path: str | Path, tolerance: float = 0.25, fall_limit: float = 1.0, duration: float | None = None) -> dict[str, Any]:
    """The run summary of a bag (see :func:`twbr_ros.metrics.summarize_run`)."""
    run = load_run(path)
    target = run.target_function()
    if target is None:
        out = summarize_fall(run.traj, fall_limit)
        out["sim_time"] = float(run.traj.t[-1] - run.traj.t[0])
    else:
        out = summarize_run(run.traj, run.cmds, target, tolerance, fall_limit, duration)
    if len(run.force):
        out.update(disturbance_metrics(run.traj, run.force, fall_limit))
    if len(run.odom):
        t, x, y = run.odom[-1]
        i = int(np.argmin(np.abs(run.traj.t - t)))
        out["odometry_drift"] = float(math.hypot(run.traj.x[i] - x, run.traj.y[i] - y)) if abs(run.traj.t[i] - t) < 0.02 else None
    return out


def plot_bag(path: str | Path, png: str | Path, title: str = "") -> Path:
    from twbr_ros.plots import plot_run

    run = load_run(path)
    return plot_run(run.traj, Path(png), run.cmds, run.target_function(), title or Path(path).name)
