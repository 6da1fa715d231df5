"""``twbr-planner``: artificial potential field planner (thesis chapter 3): ``odom`` (and
``goal_pose``) in, ``cmd_vel`` setpoints out (``linear.x`` forward speed, ``angular.z`` yaw
rate), one per odom message, and the target it steered for on ``planner/target``
(PointStamped, for analysis of moving targets). Reports "goal reached" on ``/diagnostics``."""

from __future__ import annotations

import math
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import PointStamped, PoseStamped, Twist, TwistStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node

from twbr_ros.metrics import yaw_pitch_from_quaternion
from twbr_ros.nodes.common import Param, StartupError, declare_schema, diagnostics, run_node, schema_help
from twbr_ros.nodes.plant import _stamp_ns
from twbr_ros.planner import APFConfig, APFPlanner, Obstacle, circle_target

SCHEMA = (
    Param("goal_x", "goal x [m] in odom", (-1e6, 1e6)),
    Param("goal_y", "goal y [m] in odom", (-1e6, 1e6)),
    Param("target", "fixed goal or a target moving on a circle", choices=("fixed", "circle")),
    Param("circle_center", "[x, y] of the circle [m]"),
    Param("circle_radius", "circle radius [m]", (0.0, 1e6)),
    Param("circle_speed", "target angular speed [rad/s], > 0 counter-clockwise", (-10.0, 10.0)),
    Param("circle_phase", "target angle at t = 0 [rad]", (-10.0, 10.0)),
    Param("rho_x", "paraboloidal/conical switch distance [m]", (1e-3, 100.0)),
    Param("k2_x", "max forward speed [m/s]", (0.0, 10.0)),
    Param("rho_theta", "yaw-error switch angle [rad]", (1e-4, 3.2)),
    Param("k2_theta", "max yaw rate [rad/s]", (0.0, 10.0)),
    Param("obstacles", "flat [x, y, radius, ...] [m]; [0.0] = none"),
    Param("influence", "repulsion range beyond an obstacle's surface [m]", (1e-3, 100.0)),
    Param("k_rep", "repulsive gain", (0.0, 1e3)),
    Param("vortex", "tangential field around obstacles (local-minimum remedy)"),
    Param("goal_tolerance", "goal reached within this distance [m]", (1e-3, 100.0)),
    Param("release_distance", "drive again once this far from a reached goal [m]", (1e-3, 1e3)),
    Param("align_speed", "scale speed by max(cos(yaw error), 0)"),
    Param("brake_decel", "speed cap sqrt(2 a d) near the goal [m/s^2]; 0 = off", (0.0, 100.0)),
    Param("stamped", "publish TwistStamped stamped with the odom it answers", read_only=True),
)


class PlannerNode(Node):
    def __init__(self, **kwargs: Any) -> None:
        super().__init__("planner", **kwargs)
        p = declare_schema(self, SCHEMA, "planner", "planner.yaml")
        self.p = p
        obs = [float(v) for v in p["obstacles"]]
        if obs == [0.0]:
            obs = []
        if len(obs) % 3:
            raise StartupError(f"parameter obstacles needs triples [x, y, radius], got {len(obs)} numbers")
        if len(p["circle_center"]) != 2:
            raise StartupError("parameter circle_center must be [x, y]")
        self.cfg = APFConfig(
            rho_x=p["rho_x"], k2_x=p["k2_x"], rho_theta=p["rho_theta"], k2_theta=p["k2_theta"],
            obstacles=[Obstacle(*obs[i : i + 3]) for i in range(0, len(obs), 3)],
            influence=p["influence"], k_rep=p["k_rep"], vortex=p["vortex"],
            goal_tolerance=p["goal_tolerance"], release_distance=p["release_distance"], align_speed=p["align_speed"],
            brake_decel=p["brake_decel"],
        )
        self.apf = APFPlanner(self.cfg)
        self.goal = (p["goal_x"], p["goal_y"])
        self.reached_at: float | None = None
        self.distance = math.inf
        msg_type = TwistStamped if p["stamped"] else Twist
        self.pub = self.create_publisher(msg_type, "cmd_vel", 100)
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.pub_target = self.create_publisher(PointStamped, "planner/target", 100)
        self.create_subscription(Odometry, "odom", self._on_odom, 10)
        self.create_subscription(PoseStamped, "goal_pose", self._on_goal, 10)
        self.create_timer(1.0, self._publish_diagnostics)

    def _on_goal(self, msg: PoseStamped) -> None:
        x, y = msg.pose.position.x, msg.pose.position.y
        if not (math.isfinite(x) and math.isfinite(y)):
            self.get_logger().warning("rejected non-finite goal_pose", throttle_duration_sec=1.0)
            return
        self.goal = (x, y)
        self.p["target"] = "fixed"
        self.reached_at = None
        self.get_logger().info(f"new goal ({x:.2f}, {y:.2f})")

    def target(self, t: float) -> tuple[float, float]:
        if self.p["target"] == "circle":
            c = self.p["circle_center"]
            return circle_target(t, c[0], c[1], self.p["circle_radius"], self.p["circle_speed"], self.p["circle_phase"])
        return self.goal

    def _on_odom(self, msg: Odometry) -> None:
        pp = msg.pose.pose
        if not all(math.isfinite(v) for v in (pp.position.x, pp.position.y, pp.orientation.z, pp.orientation.w)):
            self.get_logger().warning("rejected non-finite odom", throttle_duration_sec=1.0)
            return
        t = _stamp_ns(msg.header.stamp) * 1e-9
        yaw, _ = yaw_pitch_from_quaternion(pp.orientation.x, pp.orientation.y, pp.orientation.z, pp.orientation.w)
        gx, gy = self.target(t)
        sp = self.apf.update(pp.position.x, pp.position.y, yaw, gx, gy)
        self.distance = sp.distance
        if sp.reached and self.reached_at is None:
            self.reached_at = t
            self.get_logger().info(f"goal reached at t={t:.2f} s (distance {sp.distance:.3f} m)")
            self._publish_diagnostics()
        target = PointStamped()
        target.header.stamp = msg.header.stamp
        target.header.frame_id = msg.header.frame_id
        target.point.x, target.point.y = gx, gy
        self.pub_target.publish(target)
        tw = Twist()
        tw.linear.x, tw.angular.z = sp.v, sp.yaw_rate
        if self.p["stamped"]:
            out = TwistStamped(twist=tw)
            out.header.stamp = msg.header.stamp
            out.header.frame_id = msg.child_frame_id
            self.pub.publish(out)
        else:
            self.pub.publish(tw)

    def _publish_diagnostics(self) -> None:
        message = "goal reached" if self.reached_at is not None else "driving to goal"
        values = {"goal_reached": str(self.reached_at is not None).lower(), "reached_time": "" if self.reached_at is None else f"{self.reached_at:.4f}", "distance": f"{self.distance:.4f}"}
        self.pub_diag.publish(diagnostics(self, "planner", DiagnosticStatus.OK, message, values))


def main(args: list[str] | None = None) -> int:
    return run_node(
        PlannerNode,
        args,
        lambda: schema_help("twbr-planner", __doc__.split("\n\n")[0], SCHEMA, "planner", "planner.yaml"),
        "twbr-planner",
    )


if __name__ == "__main__":
    raise SystemExit(main())
