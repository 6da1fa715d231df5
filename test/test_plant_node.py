"""The plant node over real DDS: in-process with an executor, and as a process via its entry point."""

from __future__ import annotations

import math
import time

import numpy as np
import pytest
from diagnostic_msgs.msg import DiagnosticArray
from nav_msgs.msg import Odometry
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, JointState

from conftest import run_exe, spin_until
from twbr_ros.metrics import yaw_pitch_from_quaternion
from twbr_ros.nodes.plant import SENSOR_QOS, PlantNode

JOINTS = ["left_wheel_joint", "right_wheel_joint"]


def ns(stamp) -> int:
    return stamp.sec * 1_000_000_000 + stamp.nanosec


class FakeController(Node):
    """Answers each imu sample with a joint_command carrying its stamp (or stays silent)."""

    def __init__(self, ctx, torque=(0.0, 0.0)):
        super().__init__("fake_controller", context=ctx)
        self.torque = list(torque)
        self.answer = True
        self.imu: list[Imu] = []
        self.js: list[JointState] = []
        self.clock: list[int] = []
        self.gt: list[Odometry] = []
        self.diag: list[DiagnosticArray] = []
        self.pub = self.create_publisher(JointState, "joint_command", SENSOR_QOS)
        self.create_subscription(Imu, "imu", self.on_imu, SENSOR_QOS)
        self.create_subscription(JointState, "joint_states", self.js.append, SENSOR_QOS)
        self.create_subscription(Odometry, "ground_truth/odom", self.gt.append, SENSOR_QOS)
        self.create_subscription(Clock, "/clock", lambda m: self.clock.append(ns(m.clock)), 10)
        self.create_subscription(DiagnosticArray, "/diagnostics", self.diag.append, 10)

    def on_imu(self, msg: Imu) -> None:
        self.imu.append(msg)
        if self.answer:
            self.send(msg.header.stamp, JOINTS, self.torque)

    def send(self, stamp, names, effort, position=()):
        cmd = JointState(name=list(names), effort=list(effort), position=list(position))
        cmd.header.stamp = stamp
        self.pub.publish(cmd)

    def last_diag(self) -> dict[str, str]:
        for arr in reversed(self.diag):
            for st in arr.status:
                if "plant" in st.name:
                    return {kv.key: kv.value for kv in st.values}
        return {}


def make_plant(ctx, **params):
    base = {"mode": "lockstep", "lockstep_timeout": 5.0, "diagnostics_period": 0.02, "wait_for_publishers": ["joint_command"]}
    base.update(params)
    overrides = [Parameter(k, value=v) for k, v in base.items()]
    return PlantNode(context=ctx, parameter_overrides=overrides)


@pytest.fixture
def graph(ros_context):
    nodes = []
    ex = SingleThreadedExecutor(context=ros_context)

    def build(torque=(0.0, 0.0), **params):
        ctrl = FakeController(ros_context, torque)
        plant = make_plant(ros_context, **params)
        for n in (ctrl, plant):
            ex.add_node(n)
            nodes.append(n)
        return ex, plant, ctrl

    yield build
    ex.shutdown()
    for n in nodes:
        n.destroy_node()


def test_lockstep_messages_frames_stamps_and_rest_readings(graph):
    ex, plant, ctrl = graph()
    assert spin_until(ex, lambda: len(ctrl.imu) >= 60 and len(ctrl.gt) >= 5)
    stamps = [ns(m.header.stamp) for m in ctrl.imu]
    stamps = stamps[max(i for i, t in enumerate(stamps) if t == 0):]  # sample 0 is re-sent until answered
    assert np.all(np.diff(stamps) == 2_000_000)  # 500 Hz, no gaps, no repeats after start-up
    every = [t for t in stamps[:50] if t % 10_000_000 == 0]  # clock_rate 100 Hz
    assert every and set(every) <= set(ctrl.clock)  # /clock carries the sample times at its rate
    imu = ctrl.imu[-1]
    assert imu.header.frame_id == "base_link"
    assert imu.linear_acceleration.z == pytest.approx(9.81, abs=1e-9)  # specific force at rest
    assert imu.orientation.w == pytest.approx(1.0)
    js = ctrl.js[-1]
    assert list(js.name) == JOINTS and len(js.position) == len(js.velocity) == len(js.effort) == 2
    gt = ctrl.gt[-1]
    assert (gt.header.frame_id, gt.child_frame_id) == ("odom", "base_link")
    assert gt.pose.pose.position.z == pytest.approx(0.11)


def test_lockstep_waits_for_the_answer(graph):
    ex, plant, ctrl = graph()
    assert spin_until(ex, lambda: len(ctrl.imu) >= 10)
    ctrl.answer = False
    spin_until(ex, lambda: False, timeout=0.3)
    n = len(ctrl.imu)
    held = ctrl.imu[-1].header.stamp
    spin_until(ex, lambda: False, timeout=0.5)
    assert len(ctrl.imu) == n  # no command for t_k: the plant does not advance
    ctrl.send(held, JOINTS, [0.0, 0.0])
    assert spin_until(ex, lambda: len(ctrl.imu) == n + 1, timeout=2.0)
    assert ns(ctrl.imu[-1].header.stamp) == ns(held) + 2_000_000


def test_positive_torque_drives_forward_and_tips_body_back(graph):
    ex, plant, ctrl = graph(torque=(0.5, 0.5))
    assert spin_until(ex, lambda: len(ctrl.imu) >= 50)
    imu, js = ctrl.imu[-1], ctrl.js[-1]
    assert imu.angular_velocity.y < 0  # pitch rate: body tipping backwards
    assert js.velocity[0] > 0 and js.velocity[1] > 0  # wheels turn forward relative to the body
    assert js.effort[0] == pytest.approx(0.5)
    assert plant.sim.state[6] > 0  # forward speed
    # encoder = wheel angle relative to the body (gamma - alpha)
    s = plant.sim.state
    _, pitch = yaw_pitch_from_quaternion(imu.orientation.x, imu.orientation.y, imu.orientation.z, imu.orientation.w)
    assert pitch < 0


def test_turning_torque_yaws_counter_clockwise_and_gyro_reads_body_rates(graph):
    ex, plant, ctrl = graph(torque=(-0.3, 0.3), initial_pitch=0.0)
    assert spin_until(ex, lambda: len(ctrl.imu) >= 100)
    imu = ctrl.imu[-1]
    s = plant.sim.state
    assert s[8] > 0 and imu.angular_velocity.z == pytest.approx(s[8] * math.cos(s[3]), rel=1e-6, abs=1e-9)
    assert imu.angular_velocity.x == pytest.approx(-s[8] * math.sin(s[3]), abs=1e-9)


@pytest.mark.parametrize(
    "names,effort,position",
    [
        (JOINTS, [float("nan"), 0.0], []),
        (JOINTS, [float("inf"), 0.0], []),
        (["left_wheel_joint", "elbow"], [1.0, 1.0], []),
        (["left_wheel_joint"], [1.0], []),
        (JOINTS, [1.0], []),
        (JOINTS, [], []),
        (JOINTS, [1.0, 1.0], [0.0]),
    ],
    ids=["nan", "inf", "unknown-name", "missing-joint", "short-effort", "no-effort", "position-length"],
)
def test_bad_commands_are_rejected_counted_and_never_integrated(graph, names, effort, position):
    ex, plant, ctrl = graph()
    assert spin_until(ex, lambda: len(ctrl.imu) >= 5)
    ctrl.answer = False
    spin_until(ex, lambda: False, timeout=0.2)
    before = plant.sim.state.copy()
    stamp = ctrl.imu[-1].header.stamp
    for _ in range(5):
        ctrl.send(stamp, names, effort, position)
    assert spin_until(ex, lambda: plant.counts["rejected_commands"] >= 5)
    assert np.array_equal(plant.sim.state, before)  # nothing stepped on a rejected command
    ctrl.answer = True
    ctrl.send(stamp, JOINTS, [0.0, 0.0])
    assert spin_until(ex, lambda: ctrl.last_diag().get("rejected_commands") == "5", timeout=3.0)
    assert ctrl.last_diag()["last_rejection"]
    assert np.all(np.isfinite(plant.sim.state))


def test_stale_command_means_zero_torque(graph):
    ex, plant, ctrl = graph(torque=(0.4, 0.4), command_timeout=0.05, lockstep_timeout=0.02)
    assert spin_until(ex, lambda: len(ctrl.imu) >= 20)
    assert plant.sim.applied == (0.4, 0.4)
    ctrl.answer = False  # controller goes silent: lockstep deadline misses, command ages out
    assert spin_until(ex, lambda: plant.counts["command_timeouts"] >= 1, timeout=10.0)
    spin_until(ex, lambda: False, timeout=0.3)
    assert plant.sim.applied == (0.0, 0.0)
    assert plant.counts["deadline_misses"] > 0


def test_fall_is_reported(graph):
    ex, plant, ctrl = graph(initial_pitch=0.1, diagnostics_period=1.0)
    assert spin_until(ex, lambda: plant.sim.fallen, timeout=20.0)
    assert spin_until(ex, lambda: ctrl.last_diag().get("fallen") == "true", timeout=3.0)
    assert float(ctrl.last_diag()["fall_time"]) == pytest.approx(plant.sim.fall_time)
    assert plant.sim.state[3] > 0  # fell the way it leaned


def test_entry_point_realtime_falls_forward(spawn, ros_context):
    proc = spawn("twbr-plant", "--ros-args", "-p", "initial_pitch:=0.05", "-p", "mode:=realtime")
    node = Node("listener", context=ros_context)
    gt: list[Odometry] = []
    node.create_subscription(Odometry, "ground_truth/odom", gt.append, SENSOR_QOS)
    ex = SingleThreadedExecutor(context=ros_context)
    ex.add_node(node)
    try:
        assert spin_until(ex, lambda: len(gt) > 0, timeout=20.0), "no ground truth from the plant process"
        n0, t0 = len(gt), time.monotonic()
        spin_until(ex, lambda: False, timeout=1.5)
        wall = time.monotonic() - t0
        o = gt[-1].pose.pose.orientation
        _, pitch = yaw_pitch_from_quaternion(o.x, o.y, o.z, o.w)
        assert pitch > 0.5  # fell forward in real time
        sim = (ns(gt[-1].header.stamp) - ns(gt[n0 - 1].header.stamp)) * 1e-9
        assert sim == pytest.approx(wall, abs=0.3)  # stamps follow the wall clock
        assert proc.poll() is None
    finally:
        ex.shutdown()
        node.destroy_node()


def test_entry_point_out_of_range_parameter_is_one_line():
    res = run_exe("twbr-plant", "--ros-args", "-p", "physics_rate:=5.0", timeout=30)
    assert res.returncode == 2
    lines = [ln for ln in res.stderr.strip().splitlines() if ln.strip()]
    assert lines == ["twbr-plant: parameter physics_rate=5.0 is out of range: must be in [100, 100000]"]
    res = run_exe("twbr-plant", "--ros-args", "-p", "model:=quadratic", timeout=30)
    assert res.returncode == 2 and "model" in res.stderr and "nonlinear, linearized" in res.stderr


def test_entry_point_help_lists_parameters():
    res = run_exe("twbr-plant", "--help", timeout=30)
    assert res.returncode == 0
    for p in ("mode", "physics_rate", "torque_limit", "command_timeout", "body_mass", "seed"):
        assert f"  {p} = " in res.stdout
