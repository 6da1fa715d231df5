"""Network-safety defaults every entry point applies before touching DDS (DESIGN §9)."""

from __future__ import annotations

import os


def apply_network_defaults(environ: "os._Environ[str] | dict[str, str] | None" = None) -> None:
    """Keep DDS discovery on this host unless the user chose otherwise.

    ``ROS_AUTOMATIC_DISCOVERY_RANGE`` defaults to ``LOCALHOST``; a user driving hardware on
    another host sets it to ``SUBNET`` explicitly. ``ROS_LOCALHOST_ONLY`` (the pre-Iron switch) is
    honoured: if it is set, it is left alone.
    """
    env = os.environ if environ is None else environ
    if "ROS_AUTOMATIC_DISCOVERY_RANGE" not in env and "ROS_LOCALHOST_ONLY" not in env:
        env["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
