"""A sample-and-hold closed loop in one process (no DDS): the plant core sampled at the control
rate, the controller answering each sample, torques held over the step, exactly the timing of
the lockstep graph. For tuning, unit tests and benchmarks; the graph is what scenarios run."""

from __future__ import annotations

from typing import Callable, NamedTuple

import numpy as np

from twbr_ros.controllers.base import Controller, Reference
from twbr_ros.estimation import measure
from twbr_ros.plant_core import PlantConfig, PlantSim


class LoopLog(NamedTuple):
    t: np.ndarray
    state: np.ndarray  # (n, 9) model states at the sample times
    torque: np.ndarray  # (n, 2) commanded (left, right)
    ref: np.ndarray  # (n, 2) (v, yaw_rate) setpoints
    fell: bool


def run_loop(
    controller: Controller,
    plant: PlantConfig,
    reference: Callable[[float, np.ndarray], Reference],
    duration: float,
    rate: float,
    push: Callable[[float], float] | None = None,
) -> LoopLog:
    """Run ``duration`` seconds; ``reference(t, state)`` gives the setpoint at each sample and
    ``push(t)`` a horizontal force [N] at the axle along the heading, held over the step."""
    sim = PlantSim(plant)
    dt = 1.0 / rate
    n = int(round(duration * rate))
    ts, states, torques, refs = np.empty(n), np.empty((n, 9)), np.empty((n, 2)), np.empty((n, 2))
    r = plant.params.r
    for k in range(n):
        t = k * dt
        imu, j = sim.imu(), sim.joints()
        meas = measure(t, imu.orientation, imu.angular_velocity, j.velocity, r)
        ref = reference(t, sim.state)
        tau = controller.compute(meas, ref)
        ts[k], states[k], torques[k], refs[k] = t, sim.state, tau, ref
        if push is not None:
            sim.set_wrench("base_footprint", (push(t), 0.0, 0.0), (0.0, 0.0, 0.0))
        sim.step(dt, *tau)
        if sim.fallen:
            return LoopLog(ts[: k + 1], states[: k + 1], torques[: k + 1], refs[: k + 1], True)
    return LoopLog(ts, states, torques, refs, False)
