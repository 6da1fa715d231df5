"""``twbr-plant``: the simulated robot, publishing exactly what the hardware drivers publish.

Publishes ``imu`` (sensor_msgs/Imu), ``joint_states`` (sensor_msgs/JointState, encoder readings
relative to the body), ``ground_truth/odom`` (nav_msgs/Odometry), ``/diagnostics`` and, in
lockstep, ``/clock``. Subscribes ``joint_command`` (sensor_msgs/JointState efforts [N m]) and
``disturbance`` (geometry_msgs/WrenchStamped at the axle midpoint).

Time (DESIGN §7): in ``mode:=realtime`` a wall-clock timer at ``sensor_rate`` integrates the real
elapsed time and publishes; commands are held and a stale one means zero torque. In
``mode:=lockstep`` the plant owns the clock: it publishes the sample stamped t_k (with ``/clock``),
waits for the ``joint_command`` (and ``disturbance``, when such publishers exist) stamped t_k,
integrates [t_k, t_k+1) with them held, and publishes t_k+1. A wait longer than
``lockstep_timeout`` seconds of wall time is a deadline miss: the step goes on with the held
command.
"""

from __future__ import annotations

import math
import time
from typing import Any

import rclpy
from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from geometry_msgs.msg import WrenchStamped
from nav_msgs.msg import Odometry
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy, HistoryPolicy
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import Imu, JointState

from twbr_ros.model.params import ParameterError, RobotParams, default_robot_yaml
from twbr_ros.nodes.common import Param, StartupError, declare_schema, diagnostics, hot_publisher, hot_subscription, run_node, schema_help
from twbr_ros.model.dynamics import saturate
from twbr_ros.plant_core import PlantConfig, PlantSim, RejectedInput, parse_joint_command

SCHEMA = (
    Param("mode", "time mode: realtime (wall clock) or lockstep (plant owns /clock)", choices=("realtime", "lockstep"), read_only=True),
    Param("model", "equations: nonlinear (full) or linearized (thesis eqs. 49-53)", choices=("nonlinear", "linearized"), read_only=True),
    Param("robot_file", "robot.yaml with the rigid-body parameters ('' = installed config/robot.yaml)", read_only=True),
    Param("body_mass", "body mass m [kg] overriding robot_file; -1 keeps the file's value", (-1.0, 100.0), read_only=True),
    Param("friction", "viscous wheel friction mu [N m s/rad] overriding robot_file; -1 keeps it", (-1.0, 10.0), read_only=True),
    Param("initial_pitch", "initial pitch [rad], > 0 leans forward", (-1.5, 1.5), read_only=True),
    Param("initial_x", "initial x [m]", (-1e6, 1e6), read_only=True),
    Param("initial_y", "initial y [m]", (-1e6, 1e6), read_only=True),
    Param("initial_yaw", "initial heading [rad]", (-math.pi, math.pi), read_only=True),
    Param("physics_rate", "RK4 substep rate [Hz]", (100.0, 100000.0), read_only=True),
    Param("sensor_rate", "imu/joint_states rate and lockstep step rate [Hz]", (1.0, 10000.0), read_only=True),
    Param("ground_truth_rate", "ground_truth/odom rate [Hz]", (0.1, 10000.0), read_only=True),
    Param("clock_rate", "lockstep /clock rate [Hz] (sim time other nodes see; messages carry exact stamps)", (0.1, 10000.0), read_only=True),
    Param("torque_limit", "per-wheel torque limit [N m]; 0 = none", (0.0, 1000.0)),
    Param("command_timeout", "a command older than this [s] means zero torque", (0.001, 60.0)),
    Param("fall_limit", "|pitch| [rad] past which the robot has fallen", (0.05, 1.57)),
    Param("imu_height", "IMU mount height on the body axis above the axle [m]", (-1.0, 2.0), read_only=True),
    Param("imu_gyro_noise", "gyro white-noise std [rad/s]", (0.0, 10.0), read_only=True),
    Param("imu_accel_noise", "accelerometer white-noise std [m/s^2]", (0.0, 100.0), read_only=True),
    Param("imu_orientation_noise", "orientation (pitch, yaw) white-noise std [rad]", (0.0, 1.0), read_only=True),
    Param("seed", "noise seed", (0, 2**31 - 1), read_only=True),
    Param("lockstep_timeout", "lockstep: wall seconds to wait for inputs before a deadline miss", (0.001, 600.0)),
    Param("wait_for_publishers", "lockstep: topics that must have a publisher before t = 0", read_only=True),
    Param("wait_for_subscribers", "lockstep: topics that must have a subscriber before t = 0", read_only=True),
    Param("max_sim_time", "lockstep: stop stepping at this sim time [s] (the node stays up); 0 = never", (0.0, 1e7), read_only=True),
    Param("diagnostics_period", "/diagnostics period [s] (sim time in lockstep)", (0.01, 3600.0)),
    Param("base_frame", "frame of imu and child frame of ground_truth/odom", read_only=True),
    Param("odom_frame", "frame of ground_truth/odom", read_only=True),
    Param("left_joint", "left wheel joint name", read_only=True),
    Param("right_joint", "right wheel joint name", read_only=True),
)

SENSOR_QOS = QoSProfile(depth=10, reliability=ReliabilityPolicy.RELIABLE, history=HistoryPolicy.KEEP_LAST)


def _stamp_ns(stamp: Any) -> int:
    return int(stamp.sec) * 1_000_000_000 + int(stamp.nanosec)


def _set_stamp(stamp: Any, ns: int) -> None:
    stamp.sec, stamp.nanosec = divmod(ns, 1_000_000_000)


class PlantNode(Node):
    """The simulated TWBR (see the module docstring)."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__("plant", **kwargs)
        p = declare_schema(self, SCHEMA, "plant", "plant.yaml")
        self.p = p
        try:
            robot = RobotParams.from_yaml(p["robot_file"] or default_robot_yaml())
            if p["body_mass"] >= 0:
                robot = robot.with_(m=p["body_mass"])
            if p["friction"] >= 0:
                robot = robot.with_(mu=p["friction"])
        except (ParameterError, FileNotFoundError) as err:
            raise StartupError(str(err)) from err
        if p["physics_rate"] < p["sensor_rate"]:
            raise StartupError(f"physics_rate={p['physics_rate']} must be >= sensor_rate={p['sensor_rate']}")
        self.joints = (p["left_joint"], p["right_joint"])
        self.sim = PlantSim(
            PlantConfig(
                params=robot,
                model=p["model"],
                physics_rate=p["physics_rate"],
                torque_limit=p["torque_limit"] if p["torque_limit"] > 0 else math.inf,
                initial_pitch=p["initial_pitch"],
                initial_x=p["initial_x"],
                initial_y=p["initial_y"],
                initial_yaw=p["initial_yaw"],
                imu_height=p["imu_height"],
                gyro_noise=p["imu_gyro_noise"],
                accel_noise=p["imu_accel_noise"],
                orientation_noise=p["imu_orientation_noise"],
                fall_limit=p["fall_limit"],
                seed=p["seed"],
            )
        )
        self.lockstep = p["mode"] == "lockstep"
        self.period_ns = int(round(1e9 / p["sensor_rate"]))
        self.gt_every = max(1, int(round(p["sensor_rate"] / p["ground_truth_rate"])))
        self.clock_every = max(1, int(round(p["sensor_rate"] / p["clock_rate"])))
        self.diag_every = max(1, int(round(p["diagnostics_period"] * p["sensor_rate"])))
        self.k = 0  # index of the sample last published
        self.command: tuple[float, float] | None = None
        self.command_stamp_ns = -(10**18)
        self.command_wall = -math.inf
        self.counts = {"rejected_commands": 0, "rejected_disturbances": 0, "command_timeouts": 0, "deadline_misses": 0, "late_commands": 0}
        self.last_rejection = ""
        self.timed_out = False
        self.timeout_ns = 0
        self.exit_code = 0
        self.done = False

        self.pub_imu = hot_publisher(self, Imu, "imu", SENSOR_QOS)
        self.pub_js = hot_publisher(self, JointState, "joint_states", SENSOR_QOS)
        self.pub_gt = hot_publisher(self, Odometry, "ground_truth/odom", QoSProfile(depth=100))
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        self.pub_clock = hot_publisher(self, Clock, "/clock", 10) if self.lockstep else None
        hot_subscription(self, JointState, "joint_command", self._on_command, SENSOR_QOS)
        hot_subscription(self, WrenchStamped, "disturbance", self._on_disturbance, SENSOR_QOS)
        self.add_on_set_parameters_callback(self._on_set_params)

        self._msgs = (Imu(), JointState(), Odometry())
        self._msgs[0].header.frame_id = p["base_frame"]
        self._msgs[1].name = list(self.joints)
        self._msgs[2].header.frame_id = p["odom_frame"]
        self._msgs[2].child_frame_id = p["base_frame"]

        if self.lockstep:
            self.started = False
            self.waiting: set[str] = set()
            self.got_command: tuple[float, float] | None = None
            self.got_disturbance = False
            self.published_wall = time.monotonic()
            self._graph_cache: dict[str, int] = {}
            self._graph_wall = -math.inf
            self.create_timer(0.02, self._lockstep_tick)  # deadlines and free-running; steps are event-driven
            self.get_logger().info(f"lockstep at {p['sensor_rate']:g} Hz, physics {p['physics_rate']:g} Hz")
        else:
            self.last_wall = time.monotonic()
            self.create_timer(1.0 / p["sensor_rate"], self._realtime_tick)
            self.get_logger().info(f"realtime at {p['sensor_rate']:g} Hz, physics {p['physics_rate']:g} Hz")

    # ------------------------------------------------------------------ inputs
    def _on_set_params(self, params: list[Any]) -> Any:
        from rcl_interfaces.msg import SetParametersResult

        for prm in params:
            spec = next((s for s in SCHEMA if s.name == prm.name), None)
            if spec is not None and spec.range is not None and not (spec.range[0] <= prm.value <= spec.range[1]):
                return SetParametersResult(successful=False, reason=f"{prm.name} must be in [{spec.range[0]}, {spec.range[1]}]")
        for prm in params:
            self.p[prm.name] = prm.value
            if prm.name == "torque_limit":
                self.sim.config.torque_limit = prm.value if prm.value > 0 else math.inf
            if prm.name == "fall_limit":
                self.sim.config.fall_limit = prm.value
        return SetParametersResult(successful=True)

    def _reject(self, key: str, reason: str) -> None:
        self.counts[key] += 1
        self.last_rejection = reason
        self.get_logger().warning(f"rejected {key.split('_')[1][:-1]} ({self.counts[key]} so far): {reason}", throttle_duration_sec=1.0)

    def _on_command(self, msg: JointState) -> None:
        try:
            tau = parse_joint_command(msg.name, msg.effort, msg.position, msg.velocity, self.joints)
        except RejectedInput as err:
            self._reject("rejected_commands", str(err))
            return
        stamp = _stamp_ns(msg.header.stamp)
        if self.lockstep:
            if stamp != self.k * self.period_ns:
                self.counts["late_commands"] += 1
                return
            self.command, self.command_stamp_ns = tau, stamp
            self.got_command = tau
            self._try_advance()
        else:
            # Realtime: a command is only as fresh as the sample it answers. One older than the
            # command in hand, or answering a sample from before a timeout, is a late arrival.
            if stamp <= self.command_stamp_ns or (self.timed_out and stamp < self.timeout_ns):
                self.counts["late_commands"] += 1
                return
            self.command, self.command_stamp_ns, self.command_wall = tau, stamp, time.monotonic()

    def _on_disturbance(self, msg: WrenchStamped) -> None:
        w = msg.wrench
        try:
            self.sim.set_wrench(msg.header.frame_id, (w.force.x, w.force.y, w.force.z), (w.torque.x, w.torque.y, w.torque.z))
        except RejectedInput as err:
            self._reject("rejected_disturbances", str(err))
            return
        if self.lockstep and _stamp_ns(msg.header.stamp) == self.k * self.period_ns:
            self.got_disturbance = True
            self._try_advance()

    # ------------------------------------------------------------------ stepping
    def _held_torque(self, now_ns: int, now_wall: float) -> tuple[float, float]:
        timeout = self.p["command_timeout"]
        fresh = (
            self.command is not None
            and (now_ns - self.command_stamp_ns) <= timeout * 1e9 + 1
            and (self.lockstep or now_wall - self.command_wall <= timeout)
        )
        if fresh:
            if self.timed_out:
                self.get_logger().info("joint_command resumed")
                self.timed_out = False
            return self.command  # type: ignore[return-value]
        if self.command is not None and not self.timed_out:
            self.counts["command_timeouts"] += 1
            self.timed_out = True
            self.timeout_ns = now_ns
            self.get_logger().warning(f"joint_command older than {timeout:g} s: applying zero torque")
            self.sim.applied = (0.0, 0.0)
            self._publish_diagnostics()
        return (0.0, 0.0)

    def _integrate(self, duration: float, tau: tuple[float, float]) -> None:
        was_fallen = self.sim.fallen
        if not was_fallen:
            self.sim.step(duration, *tau)
        else:  # lying on the ground: the motors still take commands, the body does not move
            lim = self.sim.config.torque_limit
            self.sim.applied = (saturate(tau[0], lim), saturate(tau[1], lim))
            self.sim.time += duration
        if self.sim.fallen and not was_fallen:
            self.get_logger().error(
                f"robot fell at t={self.sim.fall_time:.3f} s (|pitch| > {self.sim.config.fall_limit:g} rad)"
            )
            self.sim.state[6:] = 0.0
            self._publish_diagnostics()

    def _realtime_tick(self) -> None:
        now = time.monotonic()
        elapsed = min(max(now - self.last_wall, 0.0), 0.1)
        self.last_wall = now
        tau = self._held_torque(self.get_clock().now().nanoseconds, now)
        self._integrate(elapsed, tau)
        self.k += 1
        self._publish_sample(self.get_clock().now().nanoseconds)

    def _needed(self) -> set[str]:
        wall = time.monotonic()
        if wall - self._graph_wall > 0.25:
            self._graph_wall = wall
            self._graph_cache = {t: self.count_publishers(t) for t in ("joint_command", "disturbance")}
        return {t for t, n in self._graph_cache.items() if n > 0}

    def _ready_to_start(self) -> bool:
        pubs = [t for t in self.p["wait_for_publishers"] if t]
        subs = [t for t in self.p["wait_for_subscribers"] if t]
        return all(self.count_publishers(t) > 0 for t in pubs) and all(self.count_subscribers(t) > 0 for t in subs)

    def _lockstep_tick(self) -> None:
        wall = time.monotonic()
        if self.done:
            return
        if not self.started:
            if not self._ready_to_start():
                return
            self.started = True
            self._graph_wall = -math.inf
            self._begin_step()
            return
        if self.waiting and self.k == 0 and self.command is None and wall - self.published_wall > 0.25:
            self._begin_step()  # start-up: subscribers may not have matched yet; ask again
            return
        if self.waiting and wall - self.published_wall > self.p["lockstep_timeout"]:
            self.counts["deadline_misses"] += 1
            self.get_logger().warning(
                f"lockstep deadline miss at t={self.k * self.period_ns / 1e9:.3f} s waiting for {sorted(self.waiting)}",
                throttle_duration_sec=1.0,
            )
            self._advance()
            return
        deadline = wall + 0.015
        while not self.waiting and time.monotonic() < deadline and rclpy.ok(context=self.context):
            self._advance()

    def _begin_step(self) -> None:
        """Publish sample k and decide what must arrive before it can be answered."""
        self.got_command = None
        self.got_disturbance = False
        self.waiting = self._needed()
        self.published_wall = time.monotonic()
        self._publish_sample(self.k * self.period_ns)

    def _try_advance(self) -> None:
        if self.done or not self.started or not self.waiting:
            return
        if "joint_command" in self.waiting and self.got_command is None:
            return
        if "disturbance" in self.waiting and not self.got_disturbance:
            return
        self._advance()

    def _advance(self) -> None:
        t_ns = self.k * self.period_ns
        tau = self._held_torque(t_ns, time.monotonic())
        self._integrate(self.period_ns / 1e9, tau)
        self.k += 1
        max_t = self.p["max_sim_time"]
        if max_t > 0 and self.k * self.period_ns >= max_t * 1e9 - 1:
            # Publish the final sample and stop stepping; stay alive so it is delivered (the
            # runner stops us). exit_on_done ends the process instead.
            self.waiting = set()
            self.done = True
            self._publish_sample(self.k * self.period_ns, force_gt=True)
            self._publish_diagnostics()
            self.get_logger().info(f"max_sim_time {max_t:g} s reached")
            return
        self._begin_step()

    # ------------------------------------------------------------------ outputs
    def _publish_sample(self, t_ns: int, force_gt: bool = False) -> None:
        if self.pub_clock is not None and self.k % self.clock_every == 0:
            c = Clock()
            _set_stamp(c.clock, t_ns)
            self.pub_clock.publish(c)
        imu, js, gt = self._msgs
        r = self.sim.imu()
        _set_stamp(imu.header.stamp, t_ns)
        o = imu.orientation
        o.x, o.y, o.z, o.w = r.orientation
        av = imu.angular_velocity
        av.x, av.y, av.z = r.angular_velocity
        la = imu.linear_acceleration
        la.x, la.y, la.z = r.linear_acceleration
        cfg = self.sim.config
        imu.orientation_covariance[0] = imu.orientation_covariance[4] = imu.orientation_covariance[8] = cfg.orientation_noise**2
        imu.angular_velocity_covariance[0] = imu.angular_velocity_covariance[4] = imu.angular_velocity_covariance[8] = cfg.gyro_noise**2
        imu.linear_acceleration_covariance[0] = imu.linear_acceleration_covariance[4] = imu.linear_acceleration_covariance[8] = cfg.accel_noise**2
        self.pub_imu.publish(imu)
        j = self.sim.joints()
        _set_stamp(js.header.stamp, t_ns)
        js.position, js.velocity, js.effort = list(j.position), list(j.velocity), list(j.effort)
        self.pub_js.publish(js)
        if self.k % self.gt_every == 0 or force_gt:
            pos, quat, lin, ang = self.sim.ground_truth()
            _set_stamp(gt.header.stamp, t_ns)
            pp = gt.pose.pose
            pp.position.x, pp.position.y, pp.position.z = pos
            pp.orientation.x, pp.orientation.y, pp.orientation.z, pp.orientation.w = quat
            tw = gt.twist.twist
            tw.linear.x, tw.linear.y, tw.linear.z = lin
            tw.angular.x, tw.angular.y, tw.angular.z = ang
            self.pub_gt.publish(gt)
        if self.k % self.diag_every == 0:
            self._publish_diagnostics(t_ns)

    def _publish_diagnostics(self, t_ns: int | None = None) -> None:
        if t_ns is None:
            t_ns = self.k * self.period_ns if self.lockstep else self.get_clock().now().nanoseconds
        if self.sim.fallen:
            level, message = DiagnosticStatus.ERROR, f"fallen at t={self.sim.fall_time:.3f} s"
        elif self.timed_out:
            level, message = DiagnosticStatus.WARN, "joint_command timed out: zero torque"
        elif any(self.counts[k] for k in ("rejected_commands", "rejected_disturbances", "deadline_misses")):
            level, message = DiagnosticStatus.WARN, f"inputs rejected or late (last: {self.last_rejection or 'deadline miss'})"
        else:
            level, message = DiagnosticStatus.OK, "upright"
        s = self.sim.state
        values = {
            "sim_time": f"{self.sim.time:.6f}",
            "fallen": str(self.sim.fallen).lower(),
            "fall_time": "" if self.sim.fall_time is None else f"{self.sim.fall_time:.6f}",
            "pitch": f"{s[3]:.6f}",
            "applied_torque_left": f"{self.sim.applied[0]:.6f}",
            "applied_torque_right": f"{self.sim.applied[1]:.6f}",
            "last_rejection": self.last_rejection,
            **self.counts,
        }
        stamp = Clock().clock
        _set_stamp(stamp, t_ns)
        self.pub_diag.publish(diagnostics(self, "plant", level, message, values, stamp))


def main(args: list[str] | None = None) -> int:
    import sys

    return run_node(
        PlantNode,
        args,
        lambda: schema_help("twbr-plant", __doc__.split("\n\n")[0], SCHEMA, "plant", "plant.yaml"),
        "twbr-plant",
    )


if __name__ == "__main__":
    raise SystemExit(main())
