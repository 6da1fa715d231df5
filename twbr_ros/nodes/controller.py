"""``twbr-controller``: one node, the balancing law chosen by the read-only parameter
``controller`` (``pid``, ...; an unknown name fails at start listing the valid ones).

Subscribes only what a real robot provides: ``imu`` (sensor_msgs/Imu), ``joint_states``
(sensor_msgs/JointState, encoder rates relative to the body) and ``cmd_vel`` (Twist, or
TwistStamped with ``cmd_vel_stamped:=true``). Publishes ``joint_command`` (JointState efforts
[N m], stamped with the sensor sample it answers) or, with ``output:=float64_array``, a
std_msgs/Float64MultiArray [left, right] for a ros2_control forward command controller. A
``cmd_vel`` older than ``cmd_vel_timeout`` means "hold still and balance".
"""

from __future__ import annotations

import math
import time
from typing import Any

import yaml
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import Twist, TwistStamped
from rclpy.node import Node
from sensor_msgs.msg import Imu, JointState
from std_msgs.msg import Float64MultiArray

from twbr_ros.controllers import REGISTRY, ControllerError, Reference, make_controller
from twbr_ros.estimation import measure
from twbr_ros.model.params import ParameterError, RobotParams, default_robot_yaml
from twbr_ros.nodes.common import Param, StartupError, declare_schema, diagnostics, hot_publisher, hot_subscription, run_node, schema_help
from twbr_ros.nodes.plant import SENSOR_QOS, _stamp_ns
from twbr_ros.plant_core import RejectedInput, parse_wheel_velocities
from twbr_ros.resources import config_path

SCHEMA = (
    Param("controller", "control law by registry name", read_only=True),
    Param("gains_file", "gains YAML ('' = installed config/<controller>.yaml)", read_only=True),
    Param("robot_file", "nominal robot.yaml ('' = installed config/robot.yaml)", read_only=True),
    Param("torque_limit", "per-wheel torque limit [N m]; 0 = none", (0.0, 1000.0), read_only=True),
    Param("cmd_vel_timeout", "cmd_vel older than this [s] means zero setpoints", (0.001, 3600.0)),
    Param("cmd_vel_stamped", "cmd_vel is geometry_msgs/TwistStamped", read_only=True),
    Param("lockstep_cmd_period", "lockstep: wait for the cmd_vel stamped at multiples of this [s]; 0 = never", (0.0, 3600.0), read_only=True),
    Param("sync", "exact: answer a stamp once imu and joint_states have it; imu: answer every imu", choices=("exact", "imu"), read_only=True),
    Param("output", "joint_state or float64_array (ros2_control forward command controller)", choices=("joint_state", "float64_array"), read_only=True),
    Param("expected_rate", "control rate the gains are tuned for [Hz]", (1.0, 100000.0), read_only=True),
    Param("left_joint", "left wheel joint name", read_only=True),
    Param("right_joint", "right wheel joint name", read_only=True),
    Param("diagnostics_period", "/diagnostics period [s]", (0.01, 3600.0)),
)


def _finite(*xs: float) -> bool:
    return all(math.isfinite(x) for x in xs)


class ControllerNode(Node):
    """Wires sensors and setpoints to a law from :data:`twbr_ros.controllers.REGISTRY`."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("controller", **kwargs)
        p = declare_schema(self, SCHEMA, "controller", "controller.yaml")
        self.p = p
        try:
            import twbr_ros.controllers.model_based  # noqa: F401  (fills the registry)
            import twbr_ros.controllers.pid  # noqa: F401

            if p["controller"] not in REGISTRY:
                raise ControllerError(f"unknown controller {p['controller']!r}; valid: {', '.join(sorted(REGISTRY))}")
            gains_path = p["gains_file"] or config_path(f"{p['controller']}.yaml")
            gains = yaml.safe_load(open(gains_path).read()) or {}
            robot = RobotParams.from_yaml(p["robot_file"] or default_robot_yaml())
            self.law = make_controller(p["controller"], gains, robot, 1.0 / p["expected_rate"], p["torque_limit"])
        except (ControllerError, ParameterError, FileNotFoundError, OSError, yaml.YAMLError) as err:
            raise StartupError(str(err)) from err
        self.robot = robot
        self.joints = (p["left_joint"], p["right_joint"])
        self.counts = {"rejected_imu": 0, "rejected_joint_states": 0, "rejected_cmd_vel": 0, "cmd_vel_timeouts": 0, "answered": 0}
        self.last_rejection = ""
        self.imu_msg: Imu | None = None
        self.js_vel: tuple[float, float] | None = None
        self.js_stamp = -1
        self.cmd = Reference()
        self.cmd_time_ns: int | None = None
        self.cmd_stamp_ns = -1
        self.pending: int | None = None  # lockstep: a sample waiting for its cmd_vel
        self.cmd_stale = False
        self.last_stamp: int | None = None
        self.last_torque: tuple[float, float] | None = None
        self.rate_warned = False
        self.cmd_period_ns = int(round(p["lockstep_cmd_period"] * 1e9))
        self._graph_wall = -math.inf
        self._planner_seen = False
        if p["output"] == "joint_state":
            self.pub = hot_publisher(self, JointState, "joint_command", SENSOR_QOS)
        else:
            self.pub = hot_publisher(self, Float64MultiArray, "joint_command", SENSOR_QOS)
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        hot_subscription(self, Imu, "imu", self._on_imu, SENSOR_QOS)
        hot_subscription(self, JointState, "joint_states", self._on_js, SENSOR_QOS)
        if p["cmd_vel_stamped"]:
            self.create_subscription(TwistStamped, "cmd_vel", self._on_cmd_stamped, 10)
        else:
            self.create_subscription(Twist, "cmd_vel", self._on_cmd, 10)
        self.create_timer(p["diagnostics_period"], self._publish_diagnostics)
        self.get_logger().info(f"controller {p['controller']} ready (tuned for {p['expected_rate']:g} Hz)")

    # ---------------------------------------------------------------- inputs
    def _reject(self, key: str, reason: str) -> None:
        self.counts[key] += 1
        self.last_rejection = reason
        self.get_logger().warning(f"{key.replace('_', ' ')}: {reason}", throttle_duration_sec=1.0)

    def _on_imu(self, msg: Imu) -> None:
        o, w = msg.orientation, msg.angular_velocity
        if not _finite(o.x, o.y, o.z, o.w, w.x, w.y, w.z) or abs(o.x**2 + o.y**2 + o.z**2 + o.w**2 - 1.0) > 1e-3:
            self._reject("rejected_imu", "non-finite or non-unit orientation/angular velocity")
            return
        self.imu_msg = msg
        stamp = _stamp_ns(msg.header.stamp)
        if self.p["sync"] == "imu" or stamp == self.js_stamp:
            self._sample_ready(stamp)

    def _on_js(self, msg: JointState) -> None:
        try:
            self.js_vel = parse_wheel_velocities(msg.name, msg.velocity, self.joints)
        except RejectedInput as err:
            self._reject("rejected_joint_states", str(err))
            return
        self.js_stamp = _stamp_ns(msg.header.stamp)
        if self.p["sync"] == "exact" and self.imu_msg is not None and _stamp_ns(self.imu_msg.header.stamp) == self.js_stamp:
            self._sample_ready(self.js_stamp)

    def _set_cmd(self, tw: Twist, stamp_ns: int | None) -> None:
        if not _finite(tw.linear.x, tw.angular.z) or abs(tw.linear.x) > 100 or abs(tw.angular.z) > 100:
            self._reject("rejected_cmd_vel", f"bad setpoint ({tw.linear.x}, {tw.angular.z})")
            return
        self.cmd = Reference(float(tw.linear.x), float(tw.angular.z))
        self.cmd_time_ns = self.get_clock().now().nanoseconds if stamp_ns is None else stamp_ns
        if stamp_ns is not None:
            self.cmd_stamp_ns = stamp_ns
        if self.pending is not None and self.cmd_stamp_ns >= self.pending:
            stamp, self.pending = self.pending, None
            self._answer(stamp)

    def _on_cmd(self, msg: Twist) -> None:
        self._set_cmd(msg, None)

    def _on_cmd_stamped(self, msg: TwistStamped) -> None:
        self._set_cmd(msg.twist, _stamp_ns(msg.header.stamp))

    # ---------------------------------------------------------------- control
    def _planner_present(self) -> bool:
        wall = time.monotonic()
        if not self._planner_seen or wall - self._graph_wall > 0.5:  # re-ask at once until one is seen
            self._graph_wall = wall
            self._planner_seen = self.count_publishers("cmd_vel") > 0
        return self._planner_seen

    def _sample_ready(self, stamp: int) -> None:
        if self.cmd_period_ns > 0 and stamp % self.cmd_period_ns == 0 and self.cmd_stamp_ns < stamp and self._planner_present():
            self.pending = stamp  # lockstep barrier: this sample's cmd_vel is on its way
            return
        self._answer(stamp)

    def _reference(self, stamp: int) -> Reference:
        now = stamp if self.p["cmd_vel_stamped"] else self.get_clock().now().nanoseconds
        if self.cmd_time_ns is None:
            return Reference()
        if now - self.cmd_time_ns > self.p["cmd_vel_timeout"] * 1e9:
            if not self.cmd_stale:
                self.cmd_stale = True
                self.counts["cmd_vel_timeouts"] += 1
                self.get_logger().warning(f"cmd_vel older than {self.p['cmd_vel_timeout']:g} s: holding still")
            return Reference()
        self.cmd_stale = False
        return self.cmd

    def _answer(self, stamp: int) -> None:
        if self.imu_msg is None or self.js_vel is None:
            return
        if stamp == self.last_stamp and self.last_torque is not None:
            self._publish(*self.last_torque)  # a re-sent sample (lockstep start-up): same answer, law untouched
            return
        if self.last_stamp is not None and stamp > self.last_stamp:
            dt = (stamp - self.last_stamp) * 1e-9
            rate = 1.0 / dt
            if not self.rate_warned and abs(rate - self.p["expected_rate"]) > 0.2 * self.p["expected_rate"]:
                self.rate_warned = True
                self.get_logger().warning(
                    f"samples arrive at {rate:.0f} Hz but the gains are tuned for {self.p['expected_rate']:g} Hz; "
                    "the thesis pitch gains are unstable below ~400 Hz (DESIGN §10)"
                )
        self.last_stamp = stamp
        m = self.imu_msg
        o, w = m.orientation, m.angular_velocity
        meas = measure(stamp * 1e-9, (o.x, o.y, o.z, o.w), (w.x, w.y, w.z), self.js_vel, self.robot.r)
        tl, tr = self.law.compute(meas, self._reference(stamp))
        self.last_torque = (tl, tr)
        self._publish(tl, tr)
        self.counts["answered"] += 1

    def _publish(self, tl: float, tr: float) -> None:
        if self.p["output"] == "joint_state":
            cmd = JointState(name=list(self.joints), effort=[tl, tr])
            cmd.header.stamp = self.imu_msg.header.stamp  # type: ignore[union-attr]
            self.pub.publish(cmd)
        else:
            self.pub.publish(Float64MultiArray(data=[tl, tr]))

    def _publish_diagnostics(self) -> None:
        if self.cmd_stale:
            level, message = DiagnosticStatus.WARN, "cmd_vel stale: holding still"
        elif self.imu_msg is None:
            level, message = DiagnosticStatus.WARN, "no imu yet"
        else:
            level, message = DiagnosticStatus.OK, f"{self.p['controller']} running"
        values = {"controller": self.p["controller"], "last_rejection": self.last_rejection, **self.counts}
        self.pub_diag.publish(diagnostics(self, "controller", level, message, values))


def main(args: list[str] | None = None) -> int:
    return run_node(
        ControllerNode,
        args,
        lambda: schema_help("twbr-controller", __doc__.split("\n\n")[0], SCHEMA, "controller", "controller.yaml"),
        "twbr-controller",
    )


if __name__ == "__main__":
    raise SystemExit(main())
