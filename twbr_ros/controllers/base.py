"""The controller interface and the registry of laws by name (as SB3's ``policy_aliases``)."""

from __future__ import annotations

from abc import ABC, abstractmethod
from typing import Any, Callable, NamedTuple

from twbr_ros.estimation import Measurement
from twbr_ros.model.params import RobotParams


class ControllerError(ValueError):
    """Unknown law or bad gains; ``str()`` is one line for the user."""


class Reference(NamedTuple):
    v: float = 0.0  # forward speed setpoint [m/s]
    yaw_rate: float = 0.0  # yaw-rate setpoint [rad/s]


class Controller(ABC):
    """A balancing law: measurements and setpoints in, wheel torques (left, right) [N m] out."""

    def __init__(self, gains: dict[str, Any], robot: RobotParams, dt: float, torque_limit: float) -> None:
        self.gains = dict(gains)
        self.robot = robot
        self.dt = dt
        self.torque_limit = torque_limit

    @abstractmethod
    def reset(self) -> None:
        """Forget integrator and filter state."""

    @abstractmethod
    def compute(self, meas: Measurement, ref: Reference) -> tuple[float, float]:
        """Wheel torques for this sample."""

    def split(self, u: float, phi: float) -> tuple[float, float]:
        """Wheel torques from u = tau_L + tau_R and phi = d (tau_R - tau_L) / 2, each saturated."""
        lim = self.torque_limit
        tl = u / 2 - phi / self.robot.d
        tr = u / 2 + phi / self.robot.d
        if lim > 0:
            tl, tr = min(max(tl, -lim), lim), min(max(tr, -lim), lim)
        return tl, tr


REGISTRY: dict[str, Callable[..., Controller]] = {}


def register(name: str) -> Callable[[type[Controller]], type[Controller]]:
    def deco(cls: type[Controller]) -> type[Controller]:
        REGISTRY[name] = cls
        return cls

    return deco


def make_controller(name: str, gains: dict[str, Any], robot: RobotParams, dt: float, torque_limit: float) -> Controller:
    """Instantiate a registered law; an unknown name lists the valid ones."""
    import twbr_ros.controllers.model_based  # noqa: F401  (registers hsmc, lqr)
    import twbr_ros.controllers.pid  # noqa: F401  (registers itself)

    if name not in REGISTRY:
        raise ControllerError(f"unknown controller {name!r}; valid: {', '.join(sorted(REGISTRY))}")
    return REGISTRY[name](gains, robot, dt, torque_limit)
