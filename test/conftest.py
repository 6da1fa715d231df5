"""Test fixtures: every test session on a ROS domain of its own, localhost discovery only.

Fixtures follow rclpy's own tests: an explicit Context per test, initialised with the session's
domain and shut down afterwards.
"""

from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from twbr_ros.netdefaults import apply_network_defaults
from twbr_ros.procs import allocate_domain_id

apply_network_defaults()
_LEASE = allocate_domain_id()
os.environ["ROS_DOMAIN_ID"] = str(_LEASE.domain_id)

REPO = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent


@pytest.fixture(scope="session")
def domain_id() -> int:
    return _LEASE.domain_id


@pytest.fixture
def ros_context(domain_id):
    import rclpy

    ctx = rclpy.Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    yield ctx
    rclpy.try_shutdown(context=ctx)


@pytest.fixture
def spawn():
    """Start entry points as real processes; every one is stopped (by PID) after the test."""
    from twbr_ros.procs import ProcessGroup, node_env

    group = ProcessGroup(env=node_env(_LEASE.domain_id))

    def start(exe: str, *args: str, name: str | None = None):
        return group.start(name or exe, [str(BIN / exe), *args]).proc

    yield start
    group.stop(grace=5.0)


def spin_until(executor, predicate, timeout: float = 10.0) -> bool:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        executor.spin_once(timeout_sec=0.02)
    return predicate()


def run_exe(exe: str, *args: str, timeout: float = 60.0) -> subprocess.CompletedProcess:
    from twbr_ros.procs import node_env

    return subprocess.run([str(BIN / exe), *args], env=node_env(_LEASE.domain_id), capture_output=True, text=True, timeout=timeout)
