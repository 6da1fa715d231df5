"""Lockstep real-time factor of the scenario graph: process-per-node against every node composed
in one process (``twbr run --single-process``), alternated in one run; plus the floor set by
rclpy itself: the round trip of a message between two minimal rclpy processes.

Run: ``.venv/bin/python bench/bench_graph.py [--scenario navigate] [--repeats 2]``.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import textwrap
import time

from twbr_ros.procs import allocate_domain_id, node_env
from twbr_ros.runner import run_scenario
from twbr_ros.scenario import load_scenario

PING = textwrap.dedent(
    """
    import sys, time, rclpy
    from rclpy.node import Node
    from sensor_msgs.msg import JointState
    role, n_msgs = sys.argv[1], int(sys.argv[2])
    rclpy.init()
    node = Node(role)
    if role == "echo":
        pub = node.create_publisher(JointState, "b", 10)
        node.create_subscription(JointState, "a", pub.publish, 10)
        try:
            rclpy.spin(node)
        except BaseException:
            pass
    else:
        pub = node.create_publisher(JointState, "a", 10)
        st = {"k": 0, "t0": 0.0}
        msg = JointState(name=["l", "r"], effort=[0.0, 0.0])
        def on_b(m):
            st["k"] += 1
            if st["k"] == 100:
                st["t0"] = time.perf_counter()
            if st["k"] == 100 + n_msgs:
                print((time.perf_counter() - st["t0"]) / n_msgs * 1e6)
                raise SystemExit
            pub.publish(msg)
        node.create_subscription(JointState, "b", on_b, 10)
        while node.count_subscribers("a") == 0 or node.count_publishers("b") == 0:
            rclpy.spin_once(node, timeout_sec=0.05)
        time.sleep(0.5)
        pub.publish(msg)
        try:
            rclpy.spin(node)
        except SystemExit:
            pass
    """
)


def rclpy_round_trip_us(n: int = 3000) -> float:
    with allocate_domain_id() as lease:
        env = node_env(lease.domain_id)
        echo = subprocess.Popen([sys.executable, "-c", PING, "echo", "0"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        try:
            out = subprocess.run([sys.executable, "-c", PING, "ping", str(n)], env=env, capture_output=True, text=True, timeout=120)
        finally:
            echo.terminate()
            echo.wait(timeout=10)
    return float(out.stdout.strip().splitlines()[-1])


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--scenario", default="navigate")
    ap.add_argument("--repeats", type=int, default=2)
    ns = ap.parse_args()
    scn = load_scenario(ns.scenario)
    rtf: dict[str, list[float]] = {"process per node": [], "single process": []}
    for _ in range(ns.repeats):
        for mode, single in (("process per node", False), ("single process", True)):
            res = run_scenario(scn, single_process=single, plot=False)
            if not res.passed:
                print(f"  warning: {mode} run failed: {res.failures}")
            rtf[mode].append(res.real_time_factor)
    rtt = statistics.median(rclpy_round_trip_us() for _ in range(3))
    print(f"lockstep graph ({scn.name}, {scn.duration:g} s sim, 500 Hz control), median of {ns.repeats}:")
    for mode, xs in rtf.items():
        print(f"  {mode:18s} {statistics.median(xs):6.2f}x real time   (runs: {', '.join(f'{x:.2f}' for x in xs)})")
    a, b = (statistics.median(v) for v in rtf.values())
    print(f"  single process / process per node: {b / a:.2f}")
    print(f"  floor: rclpy round trip between two processes {rtt:.0f} us -> at most {1e6 / rtt / 500:.1f}x real time at 500 Hz with zero work per step")


if __name__ == "__main__":
    main()
