"""``twbr``: the project's command-line tools (``twbr --help`` lists them)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def _cmd_scenarios(ns: argparse.Namespace) -> int:
    from twbr_ros.scenario import list_scenarios

    for s in list_scenarios():
        first = s.description.split(". ")[0]
        print(f"{s.name:12s} {s.duration:6.1f} s  {first}")
    return 0


def _fmt(x, unit: str = "", spec: str = ".3f") -> str:
    return "-" if x is None else f"{x:{spec}}{unit}"


def _print_result(res, as_json: bool) -> None:
    if as_json:
        print(json.dumps({"scenario": res.scenario, "controller": res.controller, "passed": res.passed, "failures": res.failures, "real_time_factor": res.real_time_factor, **res.summary}))
        return
    s = res.summary
    ctl = f" with {res.controller}" if res.controller else ""
    print(f"scenario {res.scenario}{ctl}: {'PASS' if res.passed else 'FAIL'}  (domain {res.domain_id}; {s.get('sim_time', 0):.2f} s sim in {res.wall_time:.2f} s wall: {res.real_time_factor:.1f}x real time)")
    for f in res.failures:
        print(f"  failed: {f}")
    if "reached" in s:
        print(f"  reached: {'yes' if s['reached'] else 'no'}   time to reach: {_fmt(s['time_to_reach'], ' s', '.2f')}   final distance: {s['final_distance']:.3f} m")
        print(f"  max |pitch|: {s['max_abs_pitch']:.4f} rad   fell: {'yes at ' + _fmt(s['fall_time'], ' s', '.2f') if s['fell'] else 'no'}")
        print(f"  RMS forward-speed error: {_fmt(s.get('rms_speed_error'), ' m/s')}   RMS yaw-rate error: {_fmt(s.get('rms_yaw_rate_error'), ' rad/s')}")
        if s.get("odometry_drift") is not None:
            print(f"  odometry drift at the end: {s['odometry_drift']:.4f} m")
        if s.get("figure"):
            print(f"  figure: {s['figure']}")
    elif "fell" in s:
        if s["fell"]:
            print(f"  fell {s['fall_direction']} at t = {s['fall_time']:.3f} s (pitch {s['pitch_at_end']:+.3f} rad); the axle rolled {s['rolled']:+.3f} m")
        else:
            print(f"  stayed up; pitch at the end {s['pitch_at_end']:+.3f} rad, rolled {s['rolled']:+.3f} m")


def _cmd_run(ns: argparse.Namespace) -> int:
    from twbr_ros.runner import run_scenario
    from twbr_ros.scenario import load_scenario

    scn = load_scenario(ns.scenario)
    res = run_scenario(
        scn, controller=ns.controller, seed=ns.seed, realtime=ns.realtime, out_dir=Path(ns.out) if ns.out else None,
        single_process=ns.single_process,
    )
    _print_result(res, ns.json)
    return 0 if res.passed else 1


def _cmd_demo(ns: argparse.Namespace) -> int:
    ns.scenario, ns.controller, ns.seed, ns.realtime, ns.json, ns.single_process = "navigate_impulse", "hsmc", 0, False, False, False
    ns.out = ns.out or str(Path("bags") / "demo-navigate_impulse-hsmc")
    return _cmd_run(ns)


def _cmd_analyze(ns: argparse.Namespace) -> int:
    from twbr_ros.analysis import analyze, plot_bag

    summary = analyze(ns.bag, ns.tolerance)
    if ns.plot:
        summary["figure"] = str(plot_bag(ns.bag, ns.plot))
    if ns.json:
        print(json.dumps(summary))
        return 0
    for k, v in summary.items():
        print(f"{k:20s} {v:.4f}" if isinstance(v, float) else f"{k:20s} {v}")
    return 0


def _cmd_compare(ns: argparse.Namespace) -> int:
    from twbr_ros.analysis import analyze, load_run
    from twbr_ros.plots import plot_compare

    keys = ("reached", "time_to_reach", "final_distance", "max_abs_pitch", "rms_speed_error", "rms_yaw_rate_error", "fell")
    rows = [(b, analyze(b, ns.tolerance)) for b in ns.bags]
    print("| bag | " + " | ".join(keys) + " |")
    print("|---|" + "---|" * len(keys))
    for b, s in rows:
        cells = [("-" if s.get(k) is None else (f"{s[k]:.3f}" if isinstance(s.get(k), float) else str(s[k]))) for k in keys]
        print(f"| {b} | " + " | ".join(cells) + " |")
    if ns.plot:
        plot_compare([(str(b), load_run(b)) for b in ns.bags], Path(ns.plot))
        print(f"figure: {ns.plot}")
    return 0


def _cmd_recover(ns: argparse.Namespace) -> int:
    from twbr_ros.bag import recover

    path, n = recover(ns.bag)
    print(f"recovered {n} messages into {path}")
    return 0


def _cmd_play(ns: argparse.Namespace) -> int:
    import rclpy
    from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor

    from twbr_ros.nodes.player import PlayerNode

    rclpy.init()
    node = None
    try:
        node = PlayerNode(Path(ns.bag), ns.rate, set(ns.topics) if ns.topics else None, ns.clock, ns.loop, ns.delay, ns.wait_for_subscribers)
        ex = SingleThreadedExecutor()
        ex.add_node(node)
        ex.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            print(f"played {node.published} messages")
            node.destroy_node()
        rclpy.try_shutdown()
    return 0


def _cmd_matrix(ns: argparse.Namespace) -> int:
    from twbr_ros.matrix import run_matrix

    out = Path(ns.out)
    run_matrix(ns.controllers, ns.scenarios, out, ns.seed)
    print((out / "matrix.md").read_text())
    print(f"written: {out / 'matrix.md'}, {out / 'matrix.csv'}, {out / 'matrix.png'}")
    return 0


def build_parser() -> argparse.ArgumentParser:
    ap = argparse.ArgumentParser(prog="twbr", description="twbr_ros tools: run thesis scenarios and more.")
    sub = ap.add_subparsers(dest="command", required=True)
    p = sub.add_parser("scenarios", help="list the scenarios in config/scenarios")
    p.set_defaults(func=_cmd_scenarios)
    p = sub.add_parser("run", help="run a scenario: every node its own process, lockstep by default")
    p.add_argument("scenario", help="scenario name (twbr scenarios) or path to a scenario YAML")
    p.add_argument("--controller", help="control law (default: the scenario's), e.g. pid")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--realtime", action="store_true", help="run on the wall clock instead of lockstep")
    p.add_argument("--out", help="directory for the run's parameter files and node logs")
    p.add_argument("--json", action="store_true", help="print the summary as one JSON line")
    p.add_argument("--single-process", action="store_true", help="compose every node in one process (twbr-graph) instead of one process each")
    p.set_defaults(func=_cmd_run)
    p = sub.add_parser("analyze", help="a run's metrics (and figure) from its bag alone")
    p.add_argument("bag")
    p.add_argument("--json", action="store_true")
    p.add_argument("--plot", metavar="FILE.png")
    p.add_argument("--tolerance", type=float, default=0.25, help="goal distance that counts as reached [m]")
    p.set_defaults(func=_cmd_analyze)
    p = sub.add_parser("compare", help="one table (and overlay figure) for several bags")
    p.add_argument("bags", nargs="+")
    p.add_argument("--plot", metavar="FILE.png")
    p.add_argument("--tolerance", type=float, default=0.25)
    p.set_defaults(func=_cmd_compare)
    p = sub.add_parser("play", help="republish a bag with its recorded timing and QoS")
    p.add_argument("bag")
    p.add_argument("--rate", type=float, default=1.0)
    p.add_argument("--topics", nargs="*")
    p.add_argument("--clock", action="store_true", help="publish /clock from the log times")
    p.add_argument("--loop", action="store_true")
    p.add_argument("--delay", type=float, default=0.0, help="seconds to wait before playing")
    p.add_argument("--wait-for-subscribers", action="store_true", help="start once every played topic has a subscriber")
    p.set_defaults(func=_cmd_play)
    bag = sub.add_parser("bag", help="bag maintenance").add_subparsers(dest="bag_command", required=True)
    p = bag.add_parser("recover", help="rebuild a readable bag after the recorder was killed")
    p.add_argument("bag")
    p.set_defaults(func=_cmd_recover)
    p = sub.add_parser("matrix", help="every controller x robustness scenario, as a Markdown/CSV table and a figure")
    p.add_argument("--controllers", nargs="+", default=["pid", "hsmc", "hsmc_adaptive", "lqr"])
    p.add_argument("--scenarios", nargs="+", default=["impulse", "step", "ramp", "mass"])
    p.add_argument("--out", default="bags/matrix")
    p.add_argument("--seed", type=int, default=0)
    p.set_defaults(func=_cmd_matrix)
    p = sub.add_parser("demo", help="the README's demo: navigate to (-10, 10) through the impulse train with HSMC; summary and figure")
    p.add_argument("--out", help="output directory (default bags/demo-navigate_impulse-hsmc)")
    p.set_defaults(func=_cmd_demo)
    return ap


def main(argv: list[str] | None = None) -> int:
    from twbr_ros.netdefaults import apply_network_defaults
    from twbr_ros.bag import BagError
    from twbr_ros.scenario import ScenarioError

    apply_network_defaults()
    ns = build_parser().parse_args(argv)
    try:
        return int(ns.func(ns))
    except (ScenarioError, BagError, FileNotFoundError) as err:
        print(f"twbr: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        return 130


if __name__ == "__main__":
    raise SystemExit(main())
