"""The node behind ``twbr play``: republishes a bag's messages with their recorded timing (scaled
by ``rate``) and QoS, optionally publishing ``/clock`` from the log times, so controllers, planners
and odometry can run against a recorded robot."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import yaml
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock as ClockMsg

from twbr_ros.bag import BagError, read_messages
from twbr_ros.nodes.recorder import message_class


def _recorded_qos(bag: Path) -> dict[str, QoSProfile]:
    info = yaml.safe_load((bag / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    out = {}
    for t in info["topics_with_message_count"]:
        md = t["topic_metadata"]
        offered = md.get("offered_qos_profiles") or []
        if isinstance(offered, str):
            offered = yaml.safe_load(offered) or []
        best_effort = any(q.get("reliability") in ("best_effort", 2) for q in offered)
        latched = bool(offered) and all(q.get("durability") in ("transient_local", 1) for q in offered)
        out[md["name"]] = QoSProfile(
            depth=max([int(q.get("depth", 10) or 10) for q in offered] + [10]),
            reliability=ReliabilityPolicy.BEST_EFFORT if best_effort else ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
        )
    return out


class PlayerNode(Node):
    def __init__(
        self, bag: Path, rate: float = 1.0, topics: set[str] | None = None, clock: bool = False, loop: bool = False,
        delay: float = 0.0, wait_for_subscribers: bool = False, **kwargs: Any,
    ) -> None:
        super().__init__("player", **kwargs)
        if rate <= 0:
            raise BagError("--rate must be > 0")
        self.bag, self.rate, self.clock, self.loop = Path(bag), rate, clock, loop
        qos = _recorded_qos(self.bag)
        skip = {"/rosout", "/parameter_events"} | ({"/clock"} if clock else set())
        self.msgs = [m for m in read_messages(self.bag, topics) if m.topic not in skip]
        if not self.msgs:
            raise BagError(f"{bag}: nothing to play")
        self.msgs.sort(key=lambda m: m.log_time)
        self.pubs = {}
        for m in self.msgs:
            if m.topic not in self.pubs:
                self.pubs[m.topic] = self.create_publisher(message_class(m.msgtype), m.topic, qos.get(m.topic, QoSProfile(depth=10)))
        self.clock_pub = self.create_publisher(ClockMsg, "/clock", 10) if clock else None
        self.published = 0
        self.done = False
        self.started = False
        self.delay_until = time.monotonic() + delay
        self.wait_subs = wait_for_subscribers
        self.create_timer(0.001, self._tick, clock=Clock(clock_type=ClockType.STEADY_TIME))

    def _restart(self) -> None:
        self.i = 0
        self.t0_bag = self.msgs[0].log_time
        self.t0_wall = time.monotonic()

    def _tick(self) -> None:
        if self.done:
            return
        if not self.started:
            if time.monotonic() < self.delay_until:
                return
            if self.wait_subs and not all(p.get_subscription_count() > 0 for p in self.pubs.values()):
                return
            self.started = True
            self._restart()
        now_bag = self.t0_bag + (time.monotonic() - self.t0_wall) * self.rate * 1e9
        while self.i < len(self.msgs) and self.msgs[self.i].log_time <= now_bag:
            m = self.msgs[self.i]
            if self.clock_pub is not None:
                c = ClockMsg()
                c.clock.sec, c.clock.nanosec = divmod(m.log_time, 1_000_000_000)
                self.clock_pub.publish(c)
            self.pubs[m.topic].publish(m.data)
            self.published += 1
            self.i += 1
        if self.i >= len(self.msgs):
            if self.loop:
                self._restart()
            else:
                self.done = True
                self.get_logger().info(f"played {self.published} messages")
                self.context.try_shutdown()
