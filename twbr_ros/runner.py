"""The launch-free scenario runner behind ``twbr run``: every node as its own process through its
entry point, on a leased ROS_DOMAIN_ID, lockstep by default; an in-process observer collects what
the summary needs, then every started process is stopped by PID (SIGINT, then SIGKILL)."""

from __future__ import annotations

import math
import shutil
import sys
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

import yaml

from twbr_ros.metrics import Commands, Trajectory, odom_sample, summarize_fall, summarize_run
from twbr_ros.planner import circle_target
from twbr_ros.procs import ProcessGroup, allocate_domain_id, node_env
from twbr_ros.resources import config_path
from twbr_ros.scenario import NODE_EXECUTABLES, Scenario

ODOM_RATE = 50.0  # [Hz] odometry -> planner -> cmd_vel rate in scenario runs
READY_TOPIC = "twbr_run/ready"  # the runner's observer advertises it once it hears every publisher
OBS_QOS_DEPTH = 1000


@dataclass
class RunResult:
    scenario: str
    controller: str | None
    summary: dict[str, Any]
    passed: bool
    failures: list[str]
    wall_time: float
    domain_id: int
    out_dir: Path
    return_codes: dict[str, int | None] = field(default_factory=dict)

    @property
    def real_time_factor(self) -> float:
        sim = self.summary.get("sim_time", 0.0)
        return sim / self.wall_time if self.wall_time > 0 else math.inf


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


def node_parameters(scn: Scenario, controller: str | None, realtime: bool, seed: int) -> dict[str, dict[str, Any]]:
    """Each node's parameters: the scenario's, plus the wiring a lockstep run needs."""
    nodes = scn.nodes
    has_planner = "planner" in nodes and "odometry" in nodes
    out: dict[str, dict[str, Any]] = {}
    for node, params in nodes.items():
        p = dict(params)
        if node == "plant":
            p.setdefault("mode", "realtime" if realtime else "lockstep")
            p.setdefault("max_sim_time", 0.0 if realtime else float(scn.duration))
            p.setdefault("seed", seed)
            pubs = [READY_TOPIC] + (["joint_command"] if "controller" in nodes else [])
            subs = ["ground_truth/odom"]
            if has_planner:
                pubs += ["cmd_vel", "odom"]
            if "controller" in nodes:
                subs += ["imu", "joint_states"]
            p.setdefault("wait_for_publishers", pubs or [""])
            p.setdefault("wait_for_subscribers", subs)
        else:
            p.setdefault("use_sim_time", not realtime)
        if node == "controller":
            p.setdefault("controller", controller or scn.controller)
            if has_planner:
                p.setdefault("cmd_vel_stamped", True)
                p.setdefault("lockstep_cmd_period", 0.0 if realtime else 1.0 / ODOM_RATE)
        if node == "planner":
            p.setdefault("stamped", "controller" in nodes)
        if node == "odometry":
            p.setdefault("publish_rate", ODOM_RATE)
        out[node] = p
    return out


def odometry_drift(traj: Trajectory, odom: list[tuple[float, float, float]]) -> float:
    """Position error [m] of the last odom estimate against ground truth at the same stamp."""
    import numpy as np

    t, x, y = odom[-1]
    i = int(np.argmin(np.abs(traj.t - t)))
    return float(np.hypot(traj.x[i] - x, traj.y[i] - y)) if abs(traj.t[i] - t) < 0.02 else float("nan")


def target_function(planner: dict[str, Any]) -> Callable[[float], tuple[float, float]]:
    """The planner's target as a function of sim time, from its parameters (and its defaults)."""
    defaults = yaml.safe_load(config_path("planner.yaml").read_text())["planner"]["ros__parameters"]
    p = {**defaults, **planner}
    if p["target"] == "circle":
        c = p["circle_center"]
        return lambda t: circle_target(t, c[0], c[1], p["circle_radius"], p["circle_speed"], p["circle_phase"])
    gx, gy = float(p["goal_x"]), float(p["goal_y"])
    return lambda t: (gx, gy)


def run_scenario(
    scn: Scenario,
    controller: str | None = None,
    seed: int = 0,
    realtime: bool = False,
    out_dir: Path | None = None,
    wall_timeout: float | None = None,
    plot: bool = True,
    single_process: bool = False,
) -> RunResult:
    """Run ``scn``; a robot that fails is a result, not an exception."""
    import rclpy
    from geometry_msgs.msg import Twist, TwistStamped
    from nav_msgs.msg import Odometry
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node

    from twbr_ros.nodes.plant import SENSOR_QOS

    params = node_parameters(scn, controller, realtime, seed)
    work = Path(out_dir) if out_dir else Path(tempfile.mkdtemp(prefix=f"twbr-{scn.name}-"))
    work.mkdir(parents=True, exist_ok=True)
    samples: list[tuple[float, ...]] = []
    odom: list[tuple[float, float, float]] = []
    cmds: list[tuple[float, float, float]] = []
    walls: list[float] = []
    with allocate_domain_id() as lease:
        ctx = rclpy.Context()
        rclpy.init(context=ctx, domain_id=lease.domain_id)
        observer = Node("twbr_run_observer", context=ctx)

        def on_gt(msg: Odometry) -> None:
            p, o, tw = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist
            t = msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9
            walls.append(time.monotonic())
            samples.append(odom_sample(t, (p.x, p.y, p.z), (o.x, o.y, o.z, o.w), (tw.linear.x, tw.linear.y, tw.linear.z), (tw.angular.x, tw.angular.y, tw.angular.z)))

        from rclpy.qos import QoSProfile
        from std_msgs.msg import Empty

        deep = QoSProfile(depth=OBS_QOS_DEPTH)
        observer.create_subscription(Odometry, "ground_truth/odom", on_gt, deep)
        watched = ["ground_truth/odom"] + (["odom", "cmd_vel"] if "planner" in params and "odometry" in params else [])
        if "odometry" in params:
            observer.create_subscription(
                Odometry, "odom",
                lambda m: odom.append((m.header.stamp.sec + m.header.stamp.nanosec * 1e-9, m.pose.pose.position.x, m.pose.pose.position.y)), deep,
            )
        if "planner" in params:
            if params["planner"].get("stamped"):
                observer.create_subscription(
                    TwistStamped, "cmd_vel",
                    lambda m: cmds.append((m.header.stamp.sec + m.header.stamp.nanosec * 1e-9, m.twist.linear.x, m.twist.angular.z)), deep,
                )
            else:
                observer.create_subscription(
                    Twist, "cmd_vel", lambda m: cmds.append((samples[-1][0] if samples else 0.0, m.linear.x, m.angular.z)), deep
                )
        ex = SingleThreadedExecutor(context=ctx)
        ex.add_node(observer)
        group = ProcessGroup(env=node_env(lease.domain_id), log_dir=work / "logs")
        limit = wall_timeout if wall_timeout is not None else max(120.0, 3.0 * scn.duration + 60.0)
        t0 = time.monotonic()
        try:
            specs = []
            for node, p in params.items():
                pfile = work / f"{node}.params.yaml"
                pfile.write_text(yaml.safe_dump({node: {"ros__parameters": p}}))
                specs.append(f"{node}:{pfile}")
                if not single_process:
                    group.start(node, [executable(node), "--ros-args", "-r", f"__node:={node}", "--params-file", str(pfile)])
            if single_process:
                graph_exe = str(Path(executable("plant")).with_name("twbr-graph"))
                group.start("plant", [graph_exe, *specs])
            plant = next(m for m in group.procs if m.name == "plant")
            ready_pub = None
            heard_all: float | None = None
            while time.monotonic() - t0 < limit:
                ex.spin_once(timeout_sec=0.05)
                if ready_pub is None:
                    # Lockstep starts only after this observer has matched every publisher it
                    # records: nothing from t = 0 on is lost to discovery.
                    if heard_all is None and all(observer.count_publishers(t) > 0 for t in watched):
                        heard_all = time.monotonic()
                    if heard_all is not None and time.monotonic() - heard_all > 0.5:
                        ready_pub = observer.create_publisher(Empty, READY_TOPIC, 1)
                if plant.proc.poll() is not None:
                    break
                if samples and samples[-1][0] - samples[0][0] >= scn.duration - 1e-6:
                    break
                dead = [m.name for m in group.procs if m.proc.poll() is not None and m.name != "plant"]
                if dead and not samples:
                    break
            for _ in range(20):  # drain what is still queued
                ex.spin_once(timeout_sec=0.01)
        finally:
            codes = group.stop()
            ex.shutdown()
            observer.destroy_node()
            rclpy.try_shutdown(context=ctx)
    failures: list[str] = []
    if not samples:
        failures.append("no ground truth received (see the node logs in " + str(work / "logs") + ")")
        return RunResult(scn.name, params.get("controller", {}).get("controller"), {}, False, failures, 0.0, lease.domain_id, work, codes)
    traj = Trajectory.from_samples(samples)
    import numpy as np

    np.savetxt(work / "ground_truth.csv", np.asarray(samples), delimiter=",", header="t,x,y,yaw,pitch,v,yaw_rate", comments="")
    if cmds:
        np.savetxt(work / "cmd_vel.csv", np.asarray(cmds), delimiter=",", header="t,v,yaw_rate", comments="")
    fall_limit = float(params.get("plant", {}).get("fall_limit", 1.0))
    wall = walls[-1] - walls[0] if len(walls) > 1 else 0.0
    expect = scn.expect
    if "planner" in params:
        summary = summarize_run(
            traj, Commands.from_samples(cmds) if cmds else None, target_function(params["planner"]),
            float(expect.get("reach", 0.25)), fall_limit, scn.duration,
        )
        if not summary["reached"]:
            failures.append(f"target not reached (closest {summary['min_distance']:.3f} m > {expect.get('reach', 0.25)} m)")
    else:
        summary = summarize_fall(traj, fall_limit)
        summary["sim_time"] = float(traj.t[-1] - traj.t[0])
    if "planner" in params and plot:
        from twbr_ros.plots import plot_run

        summary["figure"] = str(plot_run(
            traj, work / "run.png", Commands.from_samples(cmds) if cmds else None,
            target_function(params["planner"]), f"{scn.name} with {params.get('controller', {}).get('controller', '-')}",
        ))
    if odom:
        summary["odometry_drift"] = odometry_drift(traj, odom)
    if "max_pitch" in expect and summary.get("max_abs_pitch", 0.0) >= float(expect["max_pitch"]):
        failures.append(f"|pitch| reached {summary['max_abs_pitch']:.3f} rad (limit {expect['max_pitch']})")
    if bool(expect.get("fall", False)) != summary["fell"]:
        failures.append("robot fell" if summary["fell"] else "robot did not fall")
    return RunResult(scn.name, params.get("controller", {}).get("controller"), summary, not failures, failures, wall, lease.domain_id, work, codes)
