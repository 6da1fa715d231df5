"""Bags: round trips, third-party readers, crash recovery, analysis and playback."""

from __future__ import annotations

import os
import signal
import time
from pathlib import Path

import pytest
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rclpy.serialization import serialize_message
from sensor_msgs.msg import Imu, JointState

from conftest import REPO, run_exe, spin_until
from twbr_ros.analysis import analyze
from twbr_ros.bag import BagError, BagWriter, bag_counts, read_messages, recover

DATA = REPO / "test" / "data" / "navigate-pid-2s"


def _imu(i: int) -> bytes:
    m = Imu()
    m.header.stamp.sec, m.header.stamp.nanosec = divmod(i * 2_000_000, 1_000_000_000)
    m.header.frame_id = "base_link"
    m.linear_acceleration.z = 9.81 + i
    return serialize_message(m)


def _js(i: int) -> bytes:
    return serialize_message(JointState(name=["left_wheel_joint", "right_wheel_joint"], position=[float(i), 0.0], velocity=[0.0, 0.0], effort=[0.0, 0.0]))


def write_bag(path: Path, n: int = 500, **kw) -> Path:
    w = BagWriter(path, **kw)
    w.add_topic("/imu", "sensor_msgs/msg/Imu")
    w.add_topic("/joint_states", "sensor_msgs/msg/JointState")
    for i in range(n):
        w.write("/imu", i * 2_000_000, _imu(i))
        w.write("/joint_states", i * 2_000_000 + 1, _js(i))
    return w.close()


@pytest.mark.parametrize("compression", ["zstd", "lz4", "none"])
def test_round_trip_with_rosbags_and_mcap_readers(tmp_path, compression):
    bag = write_bag(tmp_path / "b", compression=compression)
    from rosbags.highlevel import AnyReader
    from rosbags.typesys import Stores, get_typestore

    with AnyReader([bag], default_typestore=get_typestore(Stores.ROS2_JAZZY)) as reader:
        conns = {c.topic: c for c in reader.connections}
        assert set(conns) == {"/imu", "/joint_states"}
        zs = [reader.deserialize(raw, c.msgtype).linear_acceleration.z for c, _, raw in reader.messages(connections=[conns["/imu"]])]
    assert zs == pytest.approx([9.81 + i for i in range(500)])

    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    with open(bag / "b_0.mcap", "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        assert reader.get_header().profile == "ros2"
        summary = reader.get_summary()
        assert {s.encoding for s in summary.schemas.values()} == {"ros2msg"}
        assert {c.message_encoding for c in summary.channels.values()} == {"cdr"}
        assert all("offered_qos_profiles" in c.metadata for c in summary.channels.values())
        pos = [m.position[0] for _, ch, _, m in reader.iter_decoded_messages(topics=["/joint_states"])]
        file_counts = dict(summary.statistics.channel_message_counts)
    assert pos == [float(i) for i in range(500)]
    by_topic = {summary.channels[cid].topic: n for cid, n in file_counts.items()}
    assert bag_counts(bag) == by_topic == {"/imu": 500, "/joint_states": 500}


def test_split_by_size(tmp_path):
    bag = write_bag(tmp_path / "s", n=2000, split_size=50_000)
    files = sorted(bag.glob("*.mcap"))
    assert len(files) > 1
    assert sum(1 for _ in read_messages(bag)) == 4000


def test_missing_truncated_and_foreign_bags_are_one_line(tmp_path):
    bag = write_bag(tmp_path / "t")
    data = (bag / "t_0.mcap").read_bytes()
    (bag / "t_0.mcap").write_bytes(data[: len(data) // 2])
    for target in (tmp_path / "nope", bag):
        res = run_exe("twbr", "analyze", str(target), timeout=60)
        assert res.returncode == 2 and res.stderr.count("\n") == 1 and res.stderr.startswith("twbr: "), res.stderr
    foreign = tmp_path / "foreign"
    foreign.mkdir()
    (foreign / "x.mcap").write_bytes(b"not an mcap file at all")
    res = run_exe("twbr", "analyze", str(foreign), timeout=60)
    assert res.returncode == 2 and res.stderr.count("\n") == 1


def test_recover_after_truncation_keeps_complete_chunks(tmp_path):
    bag = write_bag(tmp_path / "r", n=3000, chunk_size=8192)
    f = bag / "r_0.mcap"
    data = f.read_bytes()
    f.write_bytes(data[: int(len(data) * 0.6)])  # the writer died: no summary, a partial chunk
    (bag / "metadata.yaml").unlink()
    with pytest.raises(BagError):
        list(read_messages(bag))
    _, n = recover(bag)
    got = list(read_messages(bag))
    assert n == len(got) > 1000
    imu = [m for m in got if m.topic == "/imu"]
    assert len(imu) >= n // 2 - 200  # a prefix of each stream, nothing invented
    assert bag_counts(bag)["/imu"] == len(imu)


def test_recorder_sigkill_mid_run_is_recoverable(tmp_path, spawn, ros_context):
    out = tmp_path / "killed"
    proc = spawn("twbr-recorder", "--ros-args", "-p", f"output:={out}", "-p", "chunk_size:=4096", "-p", "topics:=[/imu, /fast]")
    node = Node("talker", context=ros_context)
    pub = node.create_publisher(Imu, "imu", 10)
    fast = node.create_publisher(JointState, "fast", QoSProfile(depth=10, reliability=ReliabilityPolicy.BEST_EFFORT))
    ex = SingleThreadedExecutor(context=ros_context)
    ex.add_node(node)
    try:
        assert spin_until(ex, lambda: node.count_subscribers("imu") > 0 and node.count_subscribers("fast") > 0, timeout=20.0)
        spin_until(ex, lambda: False, timeout=0.5)
        for i in range(3000):
            m = Imu()
            m.header.stamp.sec, m.header.stamp.nanosec = divmod(i * 1_000_000, 1_000_000_000)
            pub.publish(m)
            fast.publish(JointState(name=["a"], position=[float(i)]))
            time.sleep(0.0005)  # ~1.5 kmsg/s: within what the publisher's depth-10 history hands over
        time.sleep(1.0)
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    finally:
        ex.shutdown()
        node.destroy_node()
    assert not (out / "metadata.yaml").exists()
    _, n = recover(out)
    got = [m for m in read_messages(out) if m.topic == "/imu"]
    be = [m for m in read_messages(out) if m.topic == "/fast"]
    assert len(got) > 2000 and len(be) > 0  # every complete 4 KiB chunk; best-effort topic recorded
    stamps = [m.data[4:12] for m in got]
    assert len(set(stamps)) == len(stamps)


def test_analyze_committed_bag():
    assert DATA.exists() and sum(f.stat().st_size for f in DATA.iterdir()) < 1_000_000
    s = analyze(DATA)
    assert not s["fell"] and not s["reached"]
    assert s["sim_time"] == pytest.approx(2.0, abs=0.02)
    assert 0.05 < s["max_abs_pitch"] < 0.15  # it leans forward to accelerate towards the goal
    assert s["odometry_drift"] < 0.01
    counts = bag_counts(DATA)
    assert counts["/imu"] == counts["/joint_states"] == 1002


def test_analyze_cli_json_and_plot(tmp_path):
    import json

    res = run_exe("twbr", "analyze", str(DATA), "--json", "--plot", str(tmp_path / "f.png"), timeout=120)
    assert res.returncode == 0, res.stderr
    s = json.loads(res.stdout)
    assert (tmp_path / "f.png").stat().st_size > 10_000 and s["samples"] == 201  # 2 s at 100 Hz, t = 0 once


def test_play_republishes_with_recorded_timing(spawn, ros_context):
    node = Node("listener", context=ros_context)
    got: list[tuple[float, int]] = []
    node.create_subscription(Imu, "imu", lambda m: got.append((time.monotonic(), m.header.stamp.nanosec)), QoSProfile(depth=2000))
    ex = SingleThreadedExecutor(context=ros_context)
    ex.add_node(node)
    try:
        spawn("twbr", "play", str(DATA), "--rate", "2.0", "--topics", "/imu", "--wait-for-subscribers")
        assert spin_until(ex, lambda: len(got) >= 1002, timeout=30.0)
        wall = got[-1][0] - got[0][0]
        assert wall == pytest.approx(1.0, abs=0.35)  # 2 s of log time at rate 2
        assert sorted({ns for _, ns in got})[:3] == [0, 2_000_000, 4_000_000]  # in order, as recorded
    finally:
        ex.shutdown()
        node.destroy_node()
