"""Recorder: loss at 10,000 msgs/s for 10 s, and how much recording slows the lockstep graph.

A publisher process sends sensor_msgs/Imu at a fixed rate to a ``twbr-recorder`` process; the
count in the bag is compared with the count sent. Then the same scenario runs with and without
the recorder, alternately, and the real-time factors are compared.
Run: ``.venv/bin/python bench/bench_recorder.py [--rate 10000] [--seconds 10] [--scenario balance]``.
"""

from __future__ import annotations

import argparse
import signal
import statistics
import subprocess
import sys
import tempfile
import textwrap
import time
from pathlib import Path

from twbr_ros.bag import bag_counts
from twbr_ros.procs import allocate_domain_id, node_env
from twbr_ros.runner import run_scenario
from twbr_ros.scenario import load_scenario

SENDER = textwrap.dedent(
    """
    import sys, time, rclpy
    from rclpy.node import Node
    from rclpy.qos import QoSProfile
    from sensor_msgs.msg import Imu
    rate, seconds = float(sys.argv[1]), float(sys.argv[2])
    rclpy.init()
    node = Node("flood")
    pub = node.create_publisher(Imu, "flood", QoSProfile(depth=1000))
    while pub.get_subscription_count() == 0:
        rclpy.spin_once(node, timeout_sec=0.05)
    time.sleep(1.0)
    msg = Imu()
    n, t0 = 0, time.perf_counter()
    total = int(rate * seconds)
    while n < total:
        due = int((time.perf_counter() - t0) * rate) + 1
        while n < min(due, total):
            msg.header.stamp.nanosec = n % 1_000_000_000
            pub.publish(msg)
            n += 1
        time.sleep(0.0005)
    elapsed = time.perf_counter() - t0
    time.sleep(2.0)
    print(n, elapsed)
    """
)


def flood(rate: float, seconds: float) -> tuple[int, int, float]:
    with allocate_domain_id() as lease, tempfile.TemporaryDirectory() as tmp:
        env = node_env(lease.domain_id)
        bag = Path(tmp) / "flood"
        exe = Path(sys.executable).with_name("twbr-recorder")
        rec = subprocess.Popen([str(exe), "--ros-args", "-p", f"output:={bag}", "-p", "topics:=[/flood]"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            out = subprocess.run([sys.executable, "-c", SENDER, str(rate), str(seconds)], env=env, capture_output=True, text=True, timeout=seconds + 120)
        finally:
            rec.send_signal(signal.SIGINT)
            rec.wait(timeout=60)
        sent, elapsed = out.stdout.split()
        return int(sent), bag_counts(bag).get("/flood", 0), float(elapsed)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--rate", type=float, default=10000.0)
    ap.add_argument("--seconds", type=float, default=10.0)
    ap.add_argument("--scenario", default="balance")
    ap.add_argument("--repeats", type=int, default=2)
    ns = ap.parse_args()
    sent, recorded, elapsed = flood(ns.rate, ns.seconds)
    print(f"recorder flood: sent {sent} Imu in {elapsed:.1f} s ({sent / elapsed:.0f}/s), recorded {recorded}, lost {sent - recorded} ({100 * (sent - recorded) / max(sent, 1):.2f} %)")
    scn = load_scenario(ns.scenario)
    rtf: dict[str, list[float]] = {"recorder on": [], "recorder off": []}
    with tempfile.TemporaryDirectory() as tmp:
        for i in range(ns.repeats):
            for label, rec in (("recorder on", True), ("recorder off", False)):
                res = run_scenario(scn, record=rec, plot=False, out_dir=Path(tmp) / f"{label.replace(' ', '_')}{i}")
                rtf[label].append(res.real_time_factor)
    on, off = statistics.median(rtf["recorder on"]), statistics.median(rtf["recorder off"])
    print(f"lockstep {scn.name}: {on:.2f}x real time recording, {off:.2f}x without: recording costs {100 * (1 - on / off):.1f} % (target < 20 %)")


if __name__ == "__main__":
    main()
