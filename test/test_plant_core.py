"""Sensor models and input checks of the simulated robot (no ROS)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from twbr_ros.plant_core import PlantConfig, PlantSim, RejectedInput, parse_joint_command, quaternion_yaw_pitch, wrench_to_world
from twbr_ros.metrics import yaw_pitch_from_quaternion


def test_parse_joint_command_orders_by_name():
    assert parse_joint_command(["right_wheel_joint", "left_wheel_joint"], [2.0, 1.0]) == (1.0, 2.0)
    with pytest.raises(RejectedInput, match="duplicate"):
        parse_joint_command(["left_wheel_joint", "left_wheel_joint"], [1.0, 1.0])


def test_quaternion_round_trip():
    for yaw in (-3.0, -0.5, 0.0, 1.2, 3.1):
        for pitch in (-1.0, 0.0, 0.3):
            assert yaw_pitch_from_quaternion(*quaternion_yaw_pitch(yaw, pitch)) == pytest.approx((yaw, pitch))


def test_wrench_frames():
    f, _ = wrench_to_world("base_footprint", (10.0, 0.0, 0.0), (0, 0, 0), alpha=0.4, theta=math.pi / 2)
    assert f == pytest.approx([0.0, 10.0, 0.0], abs=1e-12)  # along the heading, horizontal
    f, _ = wrench_to_world("base_link", (10.0, 0.0, 0.0), (0, 0, 0), alpha=0.4, theta=0.0)
    assert f == pytest.approx([10 * math.cos(0.4), 0.0, -10 * math.sin(0.4)])  # along the tilted body x
    f, _ = wrench_to_world("odom", (1.0, 2.0, 3.0), (0, 0, 0), alpha=0.4, theta=1.0)
    assert f == pytest.approx([1.0, 2.0, 3.0])
    with pytest.raises(RejectedInput):
        wrench_to_world("camera", (1, 0, 0), (0, 0, 0), 0.0, 0.0)
    with pytest.raises(RejectedInput):
        wrench_to_world("odom", (math.nan, 0, 0), (0, 0, 0), 0.0, 0.0)


def test_imu_specific_force_and_encoders():
    sim = PlantSim(PlantConfig(initial_pitch=0.2))
    r = sim.imu()
    # at rest (zero velocities) the axle-mounted IMU reads gravity rotated into the body plus the
    # axle's acceleration along the heading (which the body x/z axes split)
    vdot = sim.model.derivative(sim.state)[6]
    a = 0.2
    assert r.linear_acceleration[0] == pytest.approx(vdot * math.cos(a) - 9.81 * math.sin(a))
    assert r.linear_acceleration[2] == pytest.approx(vdot * math.sin(a) + 9.81 * math.cos(a))
    j = sim.joints()
    assert j.position == pytest.approx((-0.2, -0.2))  # wheel angle 0, body at 0.2: encoder reads -0.2
    sim.step(0.1, 0.0, 0.0)
    assert np.all(np.isfinite(sim.state))


def test_imu_noise_is_seeded():
    a = PlantSim(PlantConfig(gyro_noise=0.01, seed=3)).imu()
    b = PlantSim(PlantConfig(gyro_noise=0.01, seed=3)).imu()
    c = PlantSim(PlantConfig(gyro_noise=0.01, seed=4)).imu()
    assert a == b and a != c
