"""``twbr-recorder``: records topics to an MCAP bag in the rosbag2 layout (directory with
``metadata.yaml`` and ``.mcap`` files) that ``ros2 bag``, Foxglove, rosbags and the mcap readers
open. Every topic by default (or a list, a regex, exclusions), including topics that appear later;
subscriptions are raw (serialized CDR is written as received) with QoS matched to the publishers,
so best-effort sensor topics are recorded too. Log times are the node clock: sim time with
``use_sim_time:=true``. SIGINT/SIGTERM finalize the bag; after SIGKILL, ``twbr bag recover``.
"""

from __future__ import annotations

import importlib
import re
import time
from datetime import datetime
from pathlib import Path
from typing import Any

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from twbr_ros.bag import BagError, BagWriter, qos_dict
from twbr_ros.nodes.common import Param, StartupError, declare_schema, diagnostics, run_node, schema_help

SCHEMA = (
    Param("output", "bag directory ('' = bags/rosbag2_<date-time>)", read_only=True),
    Param("topics", "record only these topics ([''] = all)", read_only=True),
    Param("regex", "record topics matching this regular expression", read_only=True),
    Param("exclude", "never record these topics", read_only=True),
    Param("compression", "MCAP chunk compression", choices=("zstd", "lz4", "none"), read_only=True),
    Param("chunk_size", "uncompressed bytes per chunk", (1024, 1 << 30), read_only=True),
    Param("split_size", "bytes per .mcap file before a split; 0 = never", (0, 1 << 40), read_only=True),
    Param("split_duration", "seconds of log time per .mcap file; 0 = never", (0.0, 1e7), read_only=True),
    Param("discovery_period", "seconds between looks for new topics", (0.01, 60.0), read_only=True),
    Param("queue_depth", "subscription queue depth per topic", (1, 100000), read_only=True),
)


def message_class(msgtype: str) -> Any:
    pkg, _, name = msgtype.partition("/msg/")
    return getattr(importlib.import_module(f"{pkg}.msg"), name)


class RecorderNode(Node):
    def __init__(self, **kwargs: Any) -> None:
        super().__init__("recorder", **kwargs)
        p = declare_schema(self, SCHEMA, "recorder", "recorder.yaml")
        self.p = p
        out = p["output"] or str(Path("bags") / f"rosbag2_{datetime.now():%Y_%m_%d-%H_%M_%S}")
        self.only = {self._abs(t) for t in p["topics"] if t}
        self.exclude = {self._abs(t) for t in p["exclude"] if t}
        try:
            self.regex = re.compile(p["regex"]) if p["regex"] else None
            self.writer = BagWriter(out, p["compression"], p["chunk_size"], p["split_size"], int(p["split_duration"] * 1e9))
        except (re.error, BagError, OSError) as err:
            raise StartupError(str(err)) from err
        self.subs: dict[str, Any] = {}
        self.lost = 0
        self.closed = False
        self.pub_diag = self.create_publisher(DiagnosticArray, "/diagnostics", 10)
        steady = Clock(clock_type=ClockType.STEADY_TIME)  # sim time may stand still before t = 0
        self.create_timer(p["discovery_period"], self._discover, clock=steady)
        self.create_timer(1.0, self._publish_diagnostics, clock=steady)
        self._discover()
        self.get_logger().info(f"recording to {self.writer.path}")

    def _abs(self, topic: str) -> str:
        return topic if topic.startswith("/") else self.resolve_topic_name(topic)

    def _wanted(self, topic: str) -> bool:
        if topic in self.exclude:
            return False
        if self.only or self.regex:
            return topic in self.only or bool(self.regex and self.regex.search(topic))
        return True

    def _qos_for(self, topic: str) -> tuple[QoSProfile, list[dict[str, Any]]]:
        infos = self.get_publishers_info_by_topic(topic)
        best_effort = any(i.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT for i in infos)
        latched = bool(infos) and all(i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL for i in infos)
        qos = QoSProfile(
            depth=self.p["queue_depth"], history=HistoryPolicy.KEEP_LAST,
            reliability=ReliabilityPolicy.BEST_EFFORT if best_effort else ReliabilityPolicy.RELIABLE,
            durability=DurabilityPolicy.TRANSIENT_LOCAL if latched else DurabilityPolicy.VOLATILE,
        )
        offered = [
            qos_dict(
                "best_effort" if i.qos_profile.reliability == ReliabilityPolicy.BEST_EFFORT else "reliable",
                "transient_local" if i.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL else "volatile",
                depth=i.qos_profile.depth,
            )
            for i in infos
        ]
        return qos, offered

    def _discover(self) -> None:
        from rclpy.event_handler import SubscriptionEventCallbacks

        for topic, types in self.get_topic_names_and_types():
            if topic in self.subs or not self._wanted(topic) or not types:
                continue
            msgtype = types[0]
            try:
                cls = message_class(msgtype)
                self.writer.add_topic(topic, msgtype, None)
            except (ImportError, AttributeError, BagError) as err:
                self.get_logger().warning(f"cannot record {topic} ({msgtype}): {err}", throttle_duration_sec=10.0)
                self.subs[topic] = None
                continue
            qos, offered = self._qos_for(topic)
            self.writer.topics[topic].qos = offered or self.writer.topics[topic].qos

            def on_msg(data: bytes, topic: str = topic) -> None:
                self._write(topic, data)
                self._drain(topic)

            def on_lost(info: Any) -> None:
                self.lost += int(getattr(info, "total_count_change", 1))

            self.subs[topic] = self.create_subscription(
                cls, topic, on_msg, qos, raw=True, event_callbacks=SubscriptionEventCallbacks(message_lost=on_lost)
            )

    def _write(self, topic: str, data: bytes) -> None:
        if self.closed:
            return
        self.writer.write(topic, self.get_clock().now().nanoseconds, bytes(data))

    def _drain(self, topic: str, limit: int = 1000) -> None:
        """Take what else is queued on this subscription now, as the executor would one wake-up
        at a time: one wake-up per burst instead of per message keeps up with 10 kmsg/s."""
        sub = self.subs[topic]
        now = self.get_clock().now().nanoseconds
        with sub.handle:
            for _ in range(limit):
                taken = sub.handle.take_message(sub.msg_type, True)
                if taken is None:
                    return
                if not self.closed:
                    self.writer.write(topic, now, bytes(taken[0]))

    def _publish_diagnostics(self) -> None:
        level = DiagnosticStatus.WARN if self.lost else DiagnosticStatus.OK
        message = f"{self.lost} messages lost" if self.lost else "recording"
        total = sum(t.count for t in self.writer.topics.values())
        values = {"messages": total, "topics": len(self.writer.topics), "lost": self.lost, "path": self.writer.path}
        self.pub_diag.publish(diagnostics(self, "recorder", level, message, values))

    def close(self) -> None:
        if self.closed:
            return
        self.closed = True
        self.writer.custom_data["lost_messages"] = str(self.lost)
        self.writer.close()
        self.get_logger().info(f"bag closed: {self.writer.path}")

    def destroy_node(self) -> None:
        self.close()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return run_node(
        RecorderNode,
        args,
        lambda: schema_help("twbr-recorder", __doc__.split("\n\n")[0], SCHEMA, "recorder", "recorder.yaml"),
        "twbr-recorder",
    )


if __name__ == "__main__":
    raise SystemExit(main())
