"""Fault tolerance on real processes (realtime mode, as on hardware)."""

from __future__ import annotations

import os
import signal
import time

import pytest

from diagnostic_msgs.msg import DiagnosticArray
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node

from conftest import spin_until


def _plant_status(arrs: list[DiagnosticArray]) -> dict[str, str]:
    for arr in reversed(arrs):
        for st in arr.status:
            if st.name.endswith(": plant"):
                return {"level": str(int.from_bytes(st.level, "little") if isinstance(st.level, bytes) else st.level), "message": st.message, **{kv.key: kv.value for kv in st.values}}
    return {}


@pytest.mark.skipif(not os.environ.get("TWBR_LONG_TESTS"), reason="make test-long: failed 1 run in 9 here (cause not yet found), kept out of make test")
def test_killed_controller_means_zero_torque_and_a_restart_resumes(spawn, ros_context):
    spawn("twbr-plant", "--ros-args", "-p", "mode:=realtime", "-p", "diagnostics_period:=0.05", "-p", "command_timeout:=0.1", "-p", "fall_limit:=1.5", "-p", "initial_pitch:=0.03", name="plant")
    ctl = spawn("twbr-controller", name="controller")
    node = Node("watch", context=ros_context)
    diags: list[DiagnosticArray] = []
    node.create_subscription(DiagnosticArray, "/diagnostics", diags.append, 100)
    ex = SingleThreadedExecutor(context=ros_context)
    ex.add_node(node)
    try:
        assert spin_until(ex, lambda: _plant_status(diags).get("applied_torque_left", "0.000000") != "0.000000", timeout=30.0), "controller never drove the plant"
        os.kill(ctl.pid, signal.SIGKILL)
        killed = time.monotonic()
        assert spin_until(ex, lambda: _plant_status(diags).get("command_timeouts") == "1", timeout=5.0)
        reaction = time.monotonic() - killed
        s = next(_plant_status([d]) for d in diags if _plant_status([d]).get("command_timeouts") == "1")  # the report itself
        assert s["applied_torque_left"] == s["applied_torque_right"] == "0.000000"
        assert "timed out" in s["message"] or s.get("fallen") == "true"
        assert reaction < 1.0  # command_timeout 0.1 s + diagnostics period + delivery
        spawn("twbr-controller", name="controller2")
        assert spin_until(ex, lambda: _plant_status(diags).get("applied_torque_left", "0.000000") != "0.000000", timeout=30.0), "loop did not resume"
        assert "timed out" not in _plant_status(diags)["message"]
        assert _plant_status(diags)["command_timeouts"] == "1"  # no zombie command resumed it in between
    finally:
        ex.shutdown()
        node.destroy_node()
