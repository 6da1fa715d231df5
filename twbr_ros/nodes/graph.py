"""``twbr-graph``: several twbr nodes composed in one process on one executor (the rclpy
equivalent of a component container), for comparing against process-per-node.

    twbr-graph plant:plant.params.yaml controller:controller.params.yaml ... [--ros-args ...]

Each argument names a node kind and the ``--params-file``-style YAML with its parameters.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path
from typing import Any

import yaml

from twbr_ros.netdefaults import apply_network_defaults


def _classes() -> dict[str, Any]:
    from twbr_ros.nodes.controller import ControllerNode
    from twbr_ros.nodes.disturbance import DisturbanceNode
    from twbr_ros.nodes.odometry import OdometryNode
    from twbr_ros.nodes.planner import PlannerNode
    from twbr_ros.nodes.plant import PlantNode

    return {"plant": PlantNode, "controller": ControllerNode, "planner": PlannerNode, "odometry": OdometryNode, "disturbance": DisturbanceNode}


def main(args: list[str] | None = None) -> int:
    argv = list(sys.argv if args is None else args)
    user = argv[1 : argv.index("--ros-args")] if "--ros-args" in argv else argv[1:]
    if not user or "-h" in user or "--help" in user:
        print(__doc__)
        return 0 if user else 2
    apply_network_defaults()
    import rclpy
    from rclpy.executors import ExternalShutdownException
    from rclpy.parameter import Parameter

    from twbr_ros.nodes.common import StartupError, make_executor

    classes = _classes()
    rclpy.init(args=argv)
    nodes = []
    try:
        ex = make_executor(os.environ.get("TWBR_EXECUTOR", "single"))
        for spec in user:
            kind, _, path = spec.partition(":")
            if kind not in classes:
                print(f"twbr-graph: unknown node kind {kind!r} (known: {', '.join(classes)})", file=sys.stderr)
                return 2
            data = yaml.safe_load(Path(path).read_text()) if path else {}
            params = next(iter(data.values()))["ros__parameters"] if data else {}
            overrides = [Parameter(k, value=v) for k, v in params.items()]
            try:
                node = classes[kind](parameter_overrides=overrides)
            except StartupError as err:
                print(f"twbr-graph: {kind}: {err}", file=sys.stderr)
                return 2
            nodes.append(node)
            ex.add_node(node)
        ex.spin()
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        for n in nodes:
            n.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
