"""Physical parameters of the robot (thesis Table 1) with validation."""

from __future__ import annotations

import math
from dataclasses import asdict, dataclass, fields, replace
from pathlib import Path
from typing import Any

import yaml

#: Order of the parameter tuple the generated equations take.
PARAM_ORDER = ("m", "M", "g", "L", "Ix", "Iy", "Iz", "K", "J", "d", "r", "mu")


class ParameterError(ValueError):
    """A robot parameter is missing, unknown, of the wrong type or out of range."""


@dataclass(frozen=True)
class RobotParams:
    """Rigid-body parameters of the TWBR, SI units.

    Attributes
    ----------
    m : body mass [kg]
    M : mass of each wheel [kg]
    g : gravitational acceleration [m/s^2]
    L : axle to body centre of mass [m]
    Ix, Iy, Iz : body moments of inertia about the body axes [kg m^2]
    K : wheel moment of inertia about its diameters (x and z) [kg m^2]
    J : wheel moment of inertia about the axle [kg m^2]
    d : wheel separation [m]
    r : wheel radius [m]
    mu : viscous friction on the wheel-to-body relative speed [N m s/rad]
    """

    m: float = 6.575
    M: float = 0.2121
    g: float = 9.81
    L: float = 0.3895
    Ix: float = 1.128e-1
    Iy: float = 1.248e-1
    Iz: float = 4.641e-3
    K: float = 5.229e-3
    J: float = 2.651e-4
    d: float = 0.15
    r: float = 0.11
    mu: float = 0.01

    def __post_init__(self) -> None:
        for f in fields(self):
            value = getattr(self, f.name)
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ParameterError(f"robot parameter {f.name} must be a number, got {value!r}")
            if not math.isfinite(value):
                raise ParameterError(f"robot parameter {f.name} must be finite, got {value!r}")
            if f.name == "mu":
                if value < 0:
                    raise ParameterError(f"robot parameter mu (friction) must be >= 0, got {value}")
            elif value <= 0:
                raise ParameterError(f"robot parameter {f.name} must be > 0, got {value}")
            object.__setattr__(self, f.name, float(value))

    def as_tuple(self) -> tuple[float, ...]:
        """The parameters in :data:`PARAM_ORDER`, as the generated equations take them."""
        return tuple(getattr(self, n) for n in PARAM_ORDER)

    def with_(self, **changes: float) -> "RobotParams":
        """A copy with some parameters replaced (validated)."""
        return replace(self, **changes)

    def as_dict(self) -> dict[str, float]:
        return asdict(self)

    @classmethod
    def from_yaml(cls, path: str | Path) -> "RobotParams":
        """Read a ``robot.yaml`` (see ``config/robot.yaml``)."""
        path = Path(path)
        try:
            data = yaml.safe_load(path.read_text())
        except (OSError, yaml.YAMLError) as err:
            raise ParameterError(f"cannot read robot parameters from {path}: {err}") from err
        return cls.from_mapping(data or {}, source=str(path))

    @classmethod
    def from_mapping(cls, data: dict[str, Any], source: str = "robot parameters") -> "RobotParams":
        """Build from the ``robot.yaml`` key names."""
        if not isinstance(data, dict):
            raise ParameterError(f"{source}: expected a mapping of parameter names to values")
        scalar = {
            "body_mass": "m",
            "wheel_mass": "M",
            "gravity": "g",
            "com_height": "L",
            "wheel_separation": "d",
            "wheel_radius": "r",
            "friction": "mu",
        }
        vectors = {"body_inertia": ("Ix", "Iy", "Iz"), "wheel_inertia": ("K", "J")}
        kwargs: dict[str, Any] = {}
        for key, value in data.items():
            if key in scalar:
                kwargs[scalar[key]] = value
            elif key in vectors:
                names = vectors[key]
                if not isinstance(value, (list, tuple)) or len(value) != len(names):
                    raise ParameterError(f"{source}: {key} must be a list of {len(names)} numbers {names}")
                kwargs.update(zip(names, value))
            else:
                known = ", ".join(sorted([*scalar, *vectors]))
                raise ParameterError(f"{source}: unknown key {key!r} (known: {known})")
        return cls(**kwargs)


def default_robot_yaml() -> Path:
    """The installed ``config/robot.yaml`` (share directory or the source tree)."""
    from twbr_ros.resources import config_path

    return config_path("robot.yaml")
