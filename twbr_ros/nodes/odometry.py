"""``twbr-odometry``: dead reckoning from ``joint_states`` + ``imu`` to ``odom`` (nav_msgs/Odometry,
frame ``odom``, child ``base_link``, twist in ``base_link``). Uses nothing but those two topics,
so it runs unchanged on hardware."""

from __future__ import annotations

import math
from typing import Any

from nav_msgs.msg import Odometry
from rclpy.node import Node
from sensor_msgs.msg import Imu, JointState

from twbr_ros.model.params import ParameterError, RobotParams, default_robot_yaml
from twbr_ros.nodes.common import Param, StartupError, declare_schema, hot_subscription, run_node, schema_help
from twbr_ros.nodes.plant import SENSOR_QOS, _stamp_ns
from twbr_ros.odometry_core import YAW_SOURCES, DeadReckoning
from twbr_ros.plant_core import RejectedInput, parse_wheel_velocities, quaternion_yaw_pitch

SCHEMA = (
    Param("yaw_source", "heading from the gyro, the wheels or the IMU orientation", choices=YAW_SOURCES, read_only=True),
    Param("publish_rate", "odom rate [Hz], by sample stamps", (0.1, 10000.0), read_only=True),
    Param("robot_file", "robot.yaml for wheel radius and separation ('' = installed)", read_only=True),
    Param("odom_frame", "odom frame id", read_only=True),
    Param("base_frame", "child frame id", read_only=True),
    Param("left_joint", "left wheel joint name", read_only=True),
    Param("right_joint", "right wheel joint name", read_only=True),
)


class OdometryNode(Node):
    def __init__(self, **kwargs: Any) -> None:
        super().__init__("odometry", **kwargs)
        p = declare_schema(self, SCHEMA, "odometry", "odometry.yaml")
        self.p = p
        try:
            robot = RobotParams.from_yaml(p["robot_file"] or default_robot_yaml())
        except (ParameterError, FileNotFoundError) as err:
            raise StartupError(str(err)) from err
        self.dr = DeadReckoning(robot.r, robot.d, p["yaw_source"])
        self.joints = (p["left_joint"], p["right_joint"])
        self.period_ns = int(round(1e9 / p["publish_rate"]))
        self.last_pub: int | None = None
        # Samples pair by stamp; a node that falls behind may see imu(k+1) before joint_states(k),
        # so both streams are buffered and each stamp is integrated once both halves arrived.
        self.imu_buf: dict[int, Imu] = {}
        self.js_buf: dict[int, tuple[float, float]] = {}
        self.rejected = 0
        self.unpaired = 0
        self.pub = self.create_publisher(Odometry, "odom", 100)
        hot_subscription(self, Imu, "imu", self._on_imu, SENSOR_QOS)
        hot_subscription(self, JointState, "joint_states", self._on_js, SENSOR_QOS)
        self.msg = Odometry()
        self.msg.header.frame_id = p["odom_frame"]
        self.msg.child_frame_id = p["base_frame"]

    def _on_imu(self, msg: Imu) -> None:
        vals = (msg.orientation.x, msg.orientation.y, msg.orientation.z, msg.orientation.w, msg.angular_velocity.x, msg.angular_velocity.y, msg.angular_velocity.z)
        if not all(math.isfinite(v) for v in vals):
            self.rejected += 1
            self.get_logger().warning("rejected non-finite imu", throttle_duration_sec=1.0)
            return
        stamp = _stamp_ns(msg.header.stamp)
        self.imu_buf[stamp] = msg
        self._try(stamp)

    def _on_js(self, msg: JointState) -> None:
        try:
            vel = parse_wheel_velocities(msg.name, msg.velocity, self.joints)
        except RejectedInput as err:
            self.rejected += 1
            self.get_logger().warning(f"rejected joint_states: {err}", throttle_duration_sec=1.0)
            return
        stamp = _stamp_ns(msg.header.stamp)
        self.js_buf[stamp] = vel  # type: ignore[assignment]
        self._try(stamp)

    def _try(self, stamp: int) -> None:
        if stamp not in self.imu_buf or stamp not in self.js_buf:
            if len(self.imu_buf) + len(self.js_buf) > 200:  # a stream stopped: forget the oldest
                for buf in (self.imu_buf, self.js_buf):
                    for old in sorted(buf)[: max(0, len(buf) - 50)]:
                        del buf[old]
                        self.unpaired += 1
            return
        imu = self.imu_buf.pop(stamp)
        vel = self.js_buf.pop(stamp)
        for buf in (self.imu_buf, self.js_buf):  # halves older than a completed sample never pair
            for old in [k for k in buf if k < stamp]:
                del buf[old]
                self.unpaired += 1
        o, w = imu.orientation, imu.angular_velocity
        pose = self.dr.update(stamp * 1e-9, vel, (o.x, o.y, o.z, o.w), (w.x, w.y, w.z))
        repeat = stamp == self.last_pub  # lockstep start-up re-sends sample 0: answer it again
        if self.last_pub is not None and not repeat and stamp // self.period_ns <= self.last_pub // self.period_ns:
            return
        self.last_pub = stamp
        m = self.msg
        m.header.stamp = imu.header.stamp
        m.pose.pose.position.x, m.pose.pose.position.y = pose.x, pose.y
        q = quaternion_yaw_pitch(pose.yaw, 0.0)
        m.pose.pose.orientation.x, m.pose.pose.orientation.y, m.pose.pose.orientation.z, m.pose.pose.orientation.w = q
        m.twist.twist.linear.x = pose.v
        m.twist.twist.angular.z = pose.yaw_rate
        self.pub.publish(m)


def main(args: list[str] | None = None) -> int:
    return run_node(
        OdometryNode,
        args,
        lambda: schema_help("twbr-odometry", __doc__.split("\n\n")[0], SCHEMA, "odometry", "odometry.yaml"),
        "twbr-odometry",
    )


if __name__ == "__main__":
    raise SystemExit(main())
