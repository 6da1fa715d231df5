"""The package builds as ament_python in a colcon workspace and its executables land where
``ros2 run twbr_ros <exe>`` looks (lib/twbr_ros)."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

from conftest import BIN, REPO

from twbr_ros.netdefaults import apply_network_defaults


def test_colcon_build_installs_executables_in_lib(tmp_path):
    src = tmp_path / "ws" / "src" / "twbr_ros"
    tracked = subprocess.run(["git", "ls-files"], cwd=REPO, capture_output=True, text=True)
    files = tracked.stdout.split() if tracked.returncode == 0 and tracked.stdout else None
    if files:
        for f in files:
            (src / f).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(REPO / f, src / f)
    else:
        shutil.copytree(REPO, src, ignore=shutil.ignore_patterns(".venv*", ".git", "build", "install", "log", "bags"))
    ws = tmp_path / "ws"
    res = subprocess.run([str(BIN / "colcon"), "build", "--event-handlers", "console_direct-"], cwd=ws, capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, res.stdout + res.stderr
    exe = ws / "install" / "twbr_ros" / "lib" / "twbr_ros" / "twbr-plant"
    assert exe.exists()
    assert (ws / "install" / "twbr_ros" / "share" / "twbr_ros" / "package.xml").exists()
    assert (ws / "install" / "twbr_ros" / "share" / "ament_index" / "resource_index" / "packages" / "twbr_ros").exists()
    env = dict(os.environ)
    site = next((ws / "install" / "twbr_ros" / "lib").glob("python3*/site-packages"))
    env["PYTHONPATH"] = f"{site}{os.pathsep}{env.get('PYTHONPATH', '')}"
    env["AMENT_PREFIX_PATH"] = f"{ws / 'install' / 'twbr_ros'}{os.pathsep}{env.get('AMENT_PREFIX_PATH', '')}"
    run = subprocess.run([sys.executable, str(exe), "--help"], env=env, capture_output=True, text=True, timeout=60)
    assert run.returncode == 0, run.stderr
    assert "physics_rate" in run.stdout


def test_package_xml_declares_ament_python_and_message_deps():
    import xml.etree.ElementTree as ET

    root = ET.parse(REPO / "package.xml").getroot()
    assert root.get("format") == "3"
    assert root.find("export/build_type").text == "ament_python"
    deps = {e.text for e in root.findall("exec_depend")}
    assert {"rclpy", "sensor_msgs", "geometry_msgs", "nav_msgs", "std_msgs", "rosgraph_msgs", "diagnostic_msgs"} <= deps


def test_network_defaults_respect_the_user():
    env: dict[str, str] = {}
    apply_network_defaults(env)
    assert env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "LOCALHOST"
    env = {"ROS_AUTOMATIC_DISCOVERY_RANGE": "SUBNET"}
    apply_network_defaults(env)
    assert env["ROS_AUTOMATIC_DISCOVERY_RANGE"] == "SUBNET"


def test_every_parameter_has_a_yaml_default_and_a_description():
    from twbr_ros.nodes.common import load_defaults
    from twbr_ros.nodes.plant import SCHEMA

    defaults = load_defaults("plant", "plant.yaml")
    assert {p.name for p in SCHEMA} == set(defaults)
    assert all(p.description for p in SCHEMA)
