"""``twbr-disturbance``: publishes ``disturbance`` (geometry_msgs/WrenchStamped) from a force
profile (impulse train, step, ramp, sine or CSV) on sim time. With ``trigger:=imu`` it answers
every sensor sample with the wrench for that stamp, so lockstep runs stay reproducible (the
plant waits for it); with ``trigger:=timer`` it publishes at ``rate``."""

from __future__ import annotations

import math
from typing import Any

from geometry_msgs.msg import WrenchStamped
from rclpy.node import Node
from sensor_msgs.msg import Imu

from twbr_ros.disturbance import PROFILES, CsvProfile, Impulse, Ramp, Sine, Step
from twbr_ros.nodes.common import Param, StartupError, declare_schema, hot_publisher, hot_subscription, run_node, schema_help
from twbr_ros.nodes.plant import SENSOR_QOS, _stamp_ns

SCHEMA = (
    Param("profile", "force profile", choices=PROFILES, read_only=True),
    Param("frame", "wrench frame id", choices=("base_footprint", "base_link", "odom"), read_only=True),
    Param("direction", "force direction [x, y, z] in that frame", read_only=True),
    Param("height", "application height on the body axis [m]; adds the moment height x F", (-2.0, 2.0), read_only=True),
    Param("trigger", "imu: one wrench per sensor sample; timer: at rate", choices=("imu", "timer"), read_only=True),
    Param("rate", "publish rate with trigger:=timer [Hz]", (0.1, 10000.0), read_only=True),
    Param("impulse_period", "[s]", (1e-3, 1e4), read_only=True),
    Param("impulse_width", "fraction of the period", (1e-4, 1.0), read_only=True),
    Param("impulse_first", "first magnitude [N]", (-1e4, 1e4), read_only=True),
    Param("impulse_increment", "added per impulse [N]", (-1e4, 1e4), read_only=True),
    Param("impulse_alternate", "alternate the sign", read_only=True),
    Param("impulse_cap", "largest magnitude [N]", (0.0, 1e5), read_only=True),
    Param("impulse_start", "[s]", (0.0, 1e6), read_only=True),
    Param("step_magnitude", "[N]", (-1e4, 1e4), read_only=True),
    Param("step_start", "[s]", (0.0, 1e6), read_only=True),
    Param("ramp_slope", "[N/s]", (-1e4, 1e4), read_only=True),
    Param("ramp_start", "[s]", (0.0, 1e6), read_only=True),
    Param("ramp_cap", "[N]", (0.0, 1e5), read_only=True),
    Param("sine_amplitude", "[N]", (0.0, 1e4), read_only=True),
    Param("sine_frequency", "[Hz]", (0.0, 1e3), read_only=True),
    Param("csv_file", "time,force CSV", read_only=True),
)


def make_profile(p: dict[str, Any]) -> Any:
    kind = p["profile"]
    if kind == "impulse":
        return Impulse(p["impulse_period"], p["impulse_width"], p["impulse_first"], p["impulse_increment"], p["impulse_alternate"], p["impulse_cap"], p["impulse_start"])
    if kind == "step":
        return Step(p["step_magnitude"], p["step_start"])
    if kind == "ramp":
        return Ramp(p["ramp_slope"], p["ramp_start"], p["ramp_cap"])
    if kind == "sine":
        return Sine(p["sine_amplitude"], p["sine_frequency"])
    if kind == "csv":
        return CsvProfile(p["csv_file"])
    return None


class DisturbanceNode(Node):
    def __init__(self, **kwargs: Any) -> None:
        super().__init__("disturbance", **kwargs)
        p = declare_schema(self, SCHEMA, "disturbance", "disturbance.yaml")
        self.p = p
        d = [float(x) for x in p["direction"]]
        norm = math.sqrt(sum(x * x for x in d))
        if len(d) != 3 or norm == 0 or not math.isfinite(norm):
            raise StartupError("parameter direction must be a non-zero [x, y, z]")
        self.dir = [x / norm for x in d]
        try:
            self.profile = make_profile(p)
        except (OSError, ValueError) as err:
            raise StartupError(f"csv_file: {err}") from err
        self.pub = hot_publisher(self, WrenchStamped, "disturbance", SENSOR_QOS)
        self.msg = WrenchStamped()
        self.msg.header.frame_id = p["frame"]
        self.last = -1
        if p["trigger"] == "imu":
            hot_subscription(self, Imu, "imu", self._on_imu, SENSOR_QOS)
        else:
            self.create_timer(1.0 / p["rate"], lambda: self._publish(self.get_clock().now().nanoseconds))

    def force(self, t: float) -> float:
        return 0.0 if self.profile is None else self.profile.force(t)

    def _on_imu(self, msg: Imu) -> None:
        stamp = _stamp_ns(msg.header.stamp)
        if stamp == self.last:
            self._publish(stamp)  # a re-sent sample: answer it again
            return
        self.last = stamp
        self._publish(stamp)

    def _publish(self, t_ns: int) -> None:
        f = self.force(t_ns * 1e-9)
        m = self.msg
        m.header.stamp.sec, m.header.stamp.nanosec = divmod(t_ns, 1_000_000_000)
        m.wrench.force.x, m.wrench.force.y, m.wrench.force.z = (f * c for c in self.dir)
        h = self.p["height"]
        # moment about the axle of the force at height h on the (upright) body axis: r x F
        m.wrench.torque.x, m.wrench.torque.y, m.wrench.torque.z = (-h * f * self.dir[1], h * f * self.dir[0], 0.0)
        self.pub.publish(m)


def main(args: list[str] | None = None) -> int:
    return run_node(
        DisturbanceNode,
        args,
        lambda: schema_help("twbr-disturbance", __doc__.split("\n\n")[0], SCHEMA, "disturbance", "disturbance.yaml"),
        "twbr-disturbance",
    )


if __name__ == "__main__":
    raise SystemExit(main())
