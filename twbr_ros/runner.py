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

from twbr_ros.metrics import Trajectory, odom_sample, summarize_fall
from twbr_ros.procs import ProcessGroup, allocate_domain_id, node_env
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
            if "disturbance" in nodes:
                pubs += ["disturbance"]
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


def run_scenario(
    scn: Scenario,
    controller: str | None = None,
    seed: int = 0,
    realtime: bool = False,
    out_dir: Path | None = None,
    wall_timeout: float | None = None,
    plot: bool = True,
    single_process: bool = False,
    record: bool = True,
) -> RunResult:
    """Run ``scn``, record it to ``<out_dir>/bag`` and summarize it from that bag.

    A robot that fails is a result, not an exception. Without ``record`` the summary comes from
    the observer's own ground-truth samples (fall summary only)."""
    import rclpy
    from nav_msgs.msg import Odometry
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.node import Node
    from rclpy.qos import QoSProfile
    from std_msgs.msg import Empty

    from twbr_ros.analysis import analyze, plot_bag

    params = node_parameters(scn, controller, realtime, seed)
    ctl_name = params.get("controller", {}).get("controller")
    work = Path(out_dir) if out_dir else Path("bags") / f"{scn.name}-{ctl_name or 'none'}-{time.strftime('%Y%m%d-%H%M%S')}"
    work.mkdir(parents=True, exist_ok=True)
    bag_dir = work / "bag"
    if bag_dir.exists():
        shutil.rmtree(bag_dir)
    samples: list[tuple[float, ...]] = []
    walls: list[float] = []
    with allocate_domain_id() as lease:
        ctx = rclpy.Context()
        rclpy.init(context=ctx, domain_id=lease.domain_id)
        observer = Node("twbr_run_observer", context=ctx)

        def on_gt(msg: Odometry) -> None:
            p, o, tw = msg.pose.pose.position, msg.pose.pose.orientation, msg.twist.twist
            walls.append(time.monotonic())
            samples.append(odom_sample(msg.header.stamp.sec + msg.header.stamp.nanosec * 1e-9, (p.x, p.y, p.z), (o.x, o.y, o.z, o.w), (tw.linear.x, tw.linear.y, tw.linear.z), (tw.angular.x, tw.angular.y, tw.angular.z)))

        observer.create_subscription(Odometry, "ground_truth/odom", on_gt, QoSProfile(depth=OBS_QOS_DEPTH))
        expected = ["/ground_truth/odom", "/imu", "/joint_states", "/clock"]
        if "controller" in params:
            expected.append("/joint_command")
        if "planner" in params:
            expected += ["/cmd_vel", "/planner/target", "/odom"]
        if "disturbance" in params:
            expected.append("/disturbance")
        ex = SingleThreadedExecutor(context=ctx)
        ex.add_node(observer)
        group = ProcessGroup(env=node_env(lease.domain_id), log_dir=work / "logs")
        limit = wall_timeout if wall_timeout is not None else max(120.0, 3.0 * scn.duration + 60.0)
        t0 = time.monotonic()
        try:
            if record:
                rfile = work / "recorder.params.yaml"
                rfile.write_text(yaml.safe_dump({"recorder": {"ros__parameters": {"output": str(bag_dir), "use_sim_time": not realtime}}}))
                group.start("recorder", [str(Path(executable("plant")).with_name("twbr-recorder")), "--ros-args", "--params-file", str(rfile)])
            specs = []
            for node, p in params.items():
                pfile = work / f"{node}.params.yaml"
                pfile.write_text(yaml.safe_dump({node: {"ros__parameters": p}}))
                specs.append(f"{node}:{pfile}")
                if not single_process:
                    group.start(node, [executable(node), "--ros-args", "-r", f"__node:={node}", "--params-file", str(pfile)])
            if single_process:
                group.start("plant", [str(Path(executable("plant")).with_name("twbr-graph")), *specs])
            plant = next(m for m in group.procs if m.name == "plant")
            ready_pub = None
            heard_all: float | None = None

            def everyone_listening() -> bool:
                if observer.count_publishers("ground_truth/odom") == 0:
                    return False
                if not record:
                    return True
                for topic in expected:
                    subs = observer.get_subscriptions_info_by_topic(topic)
                    if not any(i.node_name == "recorder" for i in subs):
                        return False
                return True

            while time.monotonic() - t0 < limit:
                ex.spin_once(timeout_sec=0.05)
                if ready_pub is None:
                    # Lockstep starts only once the recorder subscribes to every topic of the
                    # graph and this observer hears the plant: nothing from t = 0 on is lost.
                    if heard_all is None and everyone_listening():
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
            for _ in range(20):  # let the recorder drain what is still in flight
                ex.spin_once(timeout_sec=0.02)
        finally:
            rec = [m for m in group.procs if m.name == "recorder"]
            others = ProcessGroup(env=group.env, procs=[m for m in group.procs if m.name != "recorder"])
            codes = others.stop()
            codes.update(ProcessGroup(env=group.env, procs=rec).stop(grace=30.0))  # SIGINT: finalize the bag
            ex.shutdown()
            observer.destroy_node()
            rclpy.try_shutdown(context=ctx)
    wall = walls[-1] - walls[0] if len(walls) > 1 else 0.0
    failures: list[str] = []
    if not samples:
        failures.append("no ground truth received (see the node logs in " + str(work / "logs") + ")")
        return RunResult(scn.name, ctl_name, {}, False, failures, 0.0, lease.domain_id, work, codes)
    expect = scn.expect
    fall_limit = float(params.get("plant", {}).get("fall_limit", 1.0))
    if record:
        summary = analyze(bag_dir, float(expect.get("reach", 0.25)), fall_limit, scn.duration)
        summary["bag"] = str(bag_dir)
        if plot and "planner" in params:
            summary["figure"] = str(plot_bag(bag_dir, work / "run.png", f"{scn.name} with {ctl_name}"))
    else:
        summary = summarize_fall(Trajectory.from_samples(samples), fall_limit)
        summary["sim_time"] = float(samples[-1][0] - samples[0][0])
    if "reached" in summary and not summary["reached"]:
        failures.append(f"target not reached (closest {summary['min_distance']:.3f} m > {expect.get('reach', 0.25)} m)")
    if "max_pitch" in expect and summary.get("max_abs_pitch", 0.0) >= float(expect["max_pitch"]):
        failures.append(f"|pitch| reached {summary['max_abs_pitch']:.3f} rad (limit {expect['max_pitch']})")
    if bool(expect.get("fall", False)) != summary["fell"]:
        failures.append("robot fell" if summary["fell"] else "robot did not fall")
    return RunResult(scn.name, ctl_name, summary, not failures, failures, wall, lease.domain_id, work, codes)
