"""Scenario files (``config/scenarios/*.yaml``): which nodes run, with which parameters, for how
long, and what counts as a pass. No rclpy here."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from twbr_ros.resources import config_path

NODE_EXECUTABLES = {
    "plant": "twbr-plant",
    "odometry": "twbr-odometry",
    "planner": "twbr-planner",
    "controller": "twbr-controller",
    "disturbance": "twbr-disturbance",
}


class ScenarioError(ValueError):
    """A scenario file is missing or malformed; ``str()`` says which and why."""


@dataclass(frozen=True)
class Scenario:
    name: str
    description: str
    duration: float
    nodes: dict[str, dict[str, Any]]
    expect: dict[str, Any] = field(default_factory=dict)
    controller: str = "pid"
    sweep: dict[str, list[float]] = field(default_factory=dict)
    path: Path | None = None


def scenario_dir() -> Path:
    return config_path("scenarios/fall.yaml").parent


def list_scenarios() -> list[Scenario]:
    return [load_scenario(p) for p in sorted(scenario_dir().glob("*.yaml"))]


def load_scenario(name_or_path: str | Path) -> Scenario:
    """A scenario by name (``navigate``) or by path to a YAML file."""
    path = Path(name_or_path)
    if not path.suffix:
        path = scenario_dir() / f"{name_or_path}.yaml"
    if not path.exists():
        known = ", ".join(p.stem for p in sorted(scenario_dir().glob("*.yaml")))
        raise ScenarioError(f"unknown scenario {str(name_or_path)!r} (known: {known})")
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as err:
        raise ScenarioError(f"{path}: not valid YAML ({err})") from err
    if not isinstance(data, dict):
        raise ScenarioError(f"{path}: expected a mapping")
    unknown = set(data) - {"name", "description", "duration", "nodes", "expect", "controller", "sweep"}
    if unknown:
        raise ScenarioError(f"{path}: unknown keys {sorted(unknown)}")
    try:
        duration = float(data["duration"])
        nodes = data["nodes"]
    except (KeyError, TypeError, ValueError) as err:
        raise ScenarioError(f"{path}: needs a numeric 'duration' and a 'nodes' mapping") from err
    if not isinstance(nodes, dict) or not all(isinstance(v, dict) or v is None for v in nodes.values()):
        raise ScenarioError(f"{path}: 'nodes' maps node names to parameter mappings")
    bad = set(nodes) - set(NODE_EXECUTABLES)
    if bad:
        raise ScenarioError(f"{path}: unknown nodes {sorted(bad)} (known: {sorted(NODE_EXECUTABLES)})")
    if duration <= 0:
        raise ScenarioError(f"{path}: duration must be > 0")
    return Scenario(
        name=str(data.get("name", path.stem)),
        description=str(data.get("description", "")).strip(),
        duration=duration,
        nodes={k: dict(v or {}) for k, v in nodes.items()},
        expect=dict(data.get("expect") or {}),
        controller=str(data.get("controller", "pid")),
        sweep={k: [float(x) for x in v] for k, v in (data.get("sweep") or {}).items()},
        path=path,
    )
