"""Locating the package's data files in a source tree, a pip install or a colcon install."""

from __future__ import annotations

import sys
from pathlib import Path

PACKAGE = "twbr_ros"


def _candidates() -> list[Path]:
    here = Path(__file__).resolve().parent
    out = [here.parent]  # source tree / editable install: <repo>/config
    try:
        from ament_index_python.packages import get_package_share_directory

        out.append(Path(get_package_share_directory(PACKAGE)))
    except Exception:  # noqa: BLE001 - ament index absent or package not registered
        pass
    out.append(Path(sys.prefix) / "share" / PACKAGE)
    return out


def config_path(name: str) -> Path:
    """Path of ``config/<name>``; raises FileNotFoundError naming where it looked."""
    tried = []
    for base in _candidates():
        p = base / "config" / name
        if p.exists():
            return p
        tried.append(str(p))
    raise FileNotFoundError(f"config file {name} not found (looked in {', '.join(tried)})")
