"""The launch-free scenario runner behind ``twbr run``: every node as its own process through its
entry point, on a leased ROS_DOMAIN_ID, lockstep by default; an in-process observer collects what
the summary needs, then every started process is stopped by PID."""

from __future__ import annotations

import math
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from twbr_ros.metrics import Trajectory, odom_sample, summarize_fall
from twbr_ros.procs import ProcessGroup, allocate_domain_id, node_env
from twbr_ros.scenario import NODE_EXECUTABLES, Scenario


@dataclass
class RunResult:
    scenario: str
    summary: dict[str, Any]
    passed: bool
    wall_time: float
    sim_time: float
    domain_id: int
    return_codes: dict[str, int | None] = field(default_factory=dict)

    @property
    def real_time_factor(self) -> float:
        return self.sim_time / self.wall_time if self.wall_time > 0 else math.inf


def executable(name: str) -> str:
    """Path of a node's entry point: beside this interpreter (venv) or on PATH."""
    exe = NODE_EXECUTABLES[name]
    here = Path(sys.executable).parent / exe
    if here.exists():
        return str(here)
    found = shutil.which(exe)
    if found is None:
        raise FileNotFoundError(f"entry point {exe} not found (is twbr_ros installed?)")
    return found


def _node_params(scn: Scenario, realtime: bool, seed: int) -> dict[str, dict[str, Any]]:
    out: dict[str, dict[str, Any]] = {}
    for node, params in scn.nodes.items():
        p = dict(params)
        if node == "plant":
            p.setdefault("mode", "realtime" if realtime else "lockstep")
            p.setdefault("max_sim_time", float(scn.duration) if not realtime else 0.0)
            p.setdefault("wait_for_subscribers", ["ground_truth/odom"])
            p.setdefault("seed", seed)
        else:
            p.setdefault("use_sim_time", not realtime)
        out[node] = p
    return out


def run_scenario(scn: Scenario, seed: int = 0, realtime: bool = False, out_dir: Path | None = None, wall_timeout: float | None = None) -> RunResult:
    """Run ``scn`` and return its summary; raises nothing for a robot that fails, only for setup."""
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from nav_msgs.msg import Odometry

    from twbr_ros.nodes.plant import SENSOR_QOS

    params = _node_params(scn, realtime, seed)
    work = Path(out_dir) if out_dir else Path(tempfile.mkdtemp(prefix=f"twbr-{scn.name}-"))
    work.mkdir(parents=True, exist_ok=True)
    with allocate_domain_id() as lease:
        env = node_env(lease.domain_id)
        ctx = rclpy.Context()
        rclpy.init(context=ctx, domain_id=lease.domain_id)
        observer = Node("twbr_run_observer", context=ctx)
        samples: list[tuple[float, ...]] = []

        def on_gt(msg: Odometry) -> None:
            p, o, tw = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist
            t = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
            samples.append(odom_sample(t, (p.x, p.y, p.z), (o.x, o.y, o.z, o.w), (tw.linear.x, tw.linear.y, tw.linear.z), (tw.angular.x, tw.angular.y, tw.angular.z)))

        observer.create_subscription(Odometry, "ground_truth/odom", on_gt, SENSOR_QOS)
        ex = SingleThreadedExecutor(context=ctx)
        ex.add_node(observer)
        group = ProcessGroup(env=env, log_dir=work / "logs")
        t0 = time.monotonic()
        limit = wall_timeout if wall_timeout is not None else max(60.0, 3.0 * scn.duration + 30.0)
        try:
            for node, p in params.items():
                pfile = work / f"{node}.params.yaml"
                pfile.write_text(yaml.safe_dump({node: {"ros__parameters": p}}))
                group.start(node, [executable(node), "--ros-args", "-r", f"__node:={node}", "--params-file", str(pfile)])
            plant = next(m for m in group.procs if m.name == "plant")
            while time.monotonic() - t0 < limit:
                ex.spin_once(timeout_sec=0.05)
                if plant.proc.poll() is not None:
                    break
                if realtime and samples and samples[-1][0] - samples[0][0] >= scn.duration:
                    break
            for _ in range(20):  # drain what is still queued
                ex.spin_once(timeout_sec=0.01)
        finally:
            wall = time.monotonic() - t0
            codes = group.stop()
            ex.shutdown()
            observer.destroy_node()
            rclpy.try_shutdown(context=ctx)
    traj = Trajectory.from_samples(samples)
    fall_limit = float(params.get("plant", {}).get("fall_limit", 1.0))
    summary = summarize_fall(traj, fall_limit)
    sim_time = float(traj.t[-1] - traj.t[0]) if len(traj.t) else 0.0
    expect = scn.expect
    passed = summary["fell"] == bool(expect.get("fall", False))
    return RunResult(scn.name, summary, passed, wall, sim_time, lease.domain_id, codes)
