"""The controller node over DDS: law selection, outputs and the stale-cmd_vel rule."""

from __future__ import annotations

import pytest
from geometry_msgs.msg import Twist
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from sensor_msgs.msg import Imu, JointState
from std_msgs.msg import Float64MultiArray

from conftest import run_exe, spin_until
from twbr_ros.nodes.controller import ControllerNode
from twbr_ros.nodes.plant import SENSOR_QOS
from twbr_ros.plant_core import quaternion_yaw_pitch


def test_unknown_controller_fails_at_start_listing_valid_ones():
    res = run_exe("twbr-controller", "--ros-args", "-p", "controller:=fuzzy", timeout=30)
    assert res.returncode == 2
    assert res.stderr.strip() == "twbr-controller: unknown controller 'fuzzy'; valid: hsmc, hsmc_adaptive, lqr, pid"


class Rig(Node):
    def __init__(self, ctx, msg_type=JointState):
        super().__init__("rig", context=ctx)
        self.out = []
        self.imu = self.create_publisher(Imu, "imu", SENSOR_QOS)
        self.js = self.create_publisher(JointState, "joint_states", SENSOR_QOS)
        self.cmd = self.create_publisher(Twist, "cmd_vel", 10)
        self.create_subscription(msg_type, "joint_command", self.out.append, SENSOR_QOS)

    def sample(self, k: int, pitch: float = 0.0):
        stamp = self.get_clock().now().to_msg()
        stamp.sec, stamp.nanosec = divmod(k * 2_000_000, 1_000_000_000)
        imu = Imu()
        imu.header.stamp = stamp
        o = imu.orientation
        o.x, o.y, o.z, o.w = quaternion_yaw_pitch(0.0, pitch)
        js = JointState(name=["left_wheel_joint", "right_wheel_joint"], position=[0.0, 0.0], velocity=[0.0, 0.0], effort=[0.0, 0.0])
        js.header.stamp = stamp
        self.imu.publish(imu)
        self.js.publish(js)
        return stamp


@pytest.fixture
def rig(ros_context):
    made = []
    ex = SingleThreadedExecutor(context=ros_context)

    def build(msg_type=JointState, **params):
        ctl = ControllerNode(context=ros_context, parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])
        r = Rig(ros_context, msg_type)
        for n in (ctl, r):
            ex.add_node(n)
            made.append(n)
        assert spin_until(ex, lambda: r.count_subscribers("imu") > 0 and r.count_publishers("joint_command") > 0)
        spin_until(ex, lambda: False, timeout=0.3)
        return ex, ctl, r

    yield build
    ex.shutdown()
    for n in made:
        n.destroy_node()


def test_answers_each_sample_with_its_stamp_and_leans_into_a_fall(rig):
    ex, ctl, r = rig()
    stamp = r.sample(1, pitch=0.02)
    assert spin_until(ex, lambda: len(r.out) >= 1)
    cmd = r.out[-1]
    assert (cmd.header.stamp.sec, cmd.header.stamp.nanosec) == (stamp.sec, stamp.nanosec)
    assert list(cmd.name) == ["left_wheel_joint", "right_wheel_joint"]
    assert cmd.effort[0] > 0 and cmd.effort[1] > 0  # drive the wheels under a forward lean


def test_float64_array_output_for_ros2_control(rig):
    ex, ctl, r = rig(Float64MultiArray, output="float64_array")
    r.sample(1, pitch=-0.02)
    assert spin_until(ex, lambda: len(r.out) >= 1)
    assert len(r.out[-1].data) == 2 and r.out[-1].data[0] < 0


def test_stale_cmd_vel_means_hold_still(rig):
    ex, ctl, r = rig(cmd_vel_timeout=0.2)
    tw = Twist()
    tw.linear.x = 1.0
    r.cmd.publish(tw)
    assert spin_until(ex, lambda: ctl.cmd_time_ns is not None)
    assert ctl._reference(0).v == 1.0
    spin_until(ex, lambda: False, timeout=0.4)
    assert ctl._reference(0) == (0.0, 0.0)
    assert ctl.counts["cmd_vel_timeouts"] == 1


def test_bad_sensor_messages_are_rejected(rig):
    ex, ctl, r = rig()
    imu = Imu()
    imu.orientation.w = float("nan")
    r.imu.publish(imu)
    r.js.publish(JointState(name=["left_wheel_joint"], velocity=[0.0]))
    assert spin_until(ex, lambda: ctl.counts["rejected_imu"] == 1 and ctl.counts["rejected_joint_states"] == 1)
    assert r.out == []
