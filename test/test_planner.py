"""APF planner core (thesis chapter 3)."""

from __future__ import annotations

import math

import pytest

from twbr_ros.planner import APFConfig, APFPlanner, Obstacle, attractive, circle_target, piecewise_field, repulsive


def test_velocity_field_is_continuous_at_rho_and_capped():
    cfg = APFConfig()
    inside = attractive(cfg.rho_x - 1e-9, 0.0, cfg)
    outside = attractive(cfg.rho_x + 1e-9, 0.0, cfg)
    assert inside[0] == pytest.approx(outside[0], abs=1e-6)
    assert math.hypot(*attractive(30.0, -40.0, cfg)) == pytest.approx(cfg.k2_x)  # conical: 1.5 m/s
    assert attractive(0.2, 0.0, cfg)[0] == pytest.approx(3.0 * 0.2)  # paraboloidal: k1 = 3
    assert piecewise_field(cfg.rho_theta, cfg.rho_theta, cfg.k2_theta) == pytest.approx(cfg.k2_theta)
    assert piecewise_field(-1.0, cfg.rho_theta, cfg.k2_theta) == pytest.approx(-math.pi / 4)
    assert cfg.k1_theta == pytest.approx(9.0, rel=1e-2)


def test_field_points_at_the_goal():
    pl = APFPlanner()
    sp = pl.update(0.0, 0.0, 0.0, -10.0, 10.0)
    assert sp.v == pytest.approx(1.5)
    assert sp.yaw_desired == pytest.approx(3 * math.pi / 4)
    assert sp.yaw_rate == pytest.approx(math.pi / 4)  # turn left, at the cap
    assert not sp.reached


def test_desired_yaw_winds_past_pi():
    pl = APFPlanner()
    yaws = []
    # a target circling the robot counter-clockwise twice
    for k in range(400):
        gx, gy = circle_target(k * 0.05, 0.0, 0.0, 5.0, 1.0, phase=math.pi / 2)
        yaws.append(pl.update(0.0, 0.0, 0.0, gx, gy).yaw_desired)
    steps = [b - a for a, b in zip(yaws, yaws[1:])]
    assert max(abs(s) for s in steps) < 0.1  # no 2 pi jumps at the atan2 seam
    assert yaws[-1] - yaws[0] > 2 * math.pi  # wound past +pi


def test_unwrapped_robot_yaw_gives_the_short_way_round():
    pl = APFPlanner()
    pl.update(0.0, 0.0, 3.1, -10.0, 0.1)
    sp = pl.update(0.0, 0.0, -3.1, -10.0, -0.1)  # robot yaw crossed the seam, so did the target bearing
    assert abs(sp.yaw_desired - (pl._yaw or 0.0)) < 0.1


def test_obstacle_repels_and_only_nearby():
    cfg = APFConfig(obstacles=[Obstacle(1.0, 0.0, 0.3)], vortex=False)
    fx, fy = repulsive(0.4, 0.0, cfg)
    assert fx < 0 and fy == pytest.approx(0.0)
    assert repulsive(-2.0, 0.0, cfg) == (0.0, 0.0)


def _holonomic_run(cfg: APFConfig, start=(-3.0, 0.0), goal=(3.0, 0.0), t_end=30.0, dt=0.01):
    """A point robot following the field exactly: isolates the planner from the dynamics."""
    from twbr_ros.planner import attractive as att

    x, y = start
    min_clear = math.inf
    for _ in range(int(t_end / dt)):
        ax, ay = att(goal[0] - x, goal[1] - y, cfg)
        rx, ry = repulsive(x, y, cfg)
        fx, fy = ax + rx, ay + ry
        n = math.hypot(fx, fy)
        if n > cfg.k2_x:
            fx, fy = fx * cfg.k2_x / n, fy * cfg.k2_x / n
        x, y = x + fx * dt, y + fy * dt
        for ob in cfg.obstacles:
            min_clear = min(min_clear, math.hypot(x - ob.x, y - ob.y) - ob.radius)
        if math.hypot(goal[0] - x, goal[1] - y) < cfg.goal_tolerance:
            return True, min_clear
    return False, min_clear


def test_local_minimum_trap_is_escaped_by_the_vortex_field():
    trap = [Obstacle(0.0, 0.0, 0.5)]  # straight between start and goal: attraction and repulsion cancel
    stuck, _ = _holonomic_run(APFConfig(obstacles=trap, vortex=False))
    assert not stuck
    reached, clearance = _holonomic_run(APFConfig(obstacles=trap, vortex=True))
    assert reached and clearance > 0.0


def test_arrival_stops_and_holds():
    pl = APFPlanner()
    sp = pl.update(-10.1, 10.0, 0.0, -10.0, 10.0)
    assert sp.reached and sp.v == 0.0 and sp.yaw_rate == 0.0
    assert pl.update(-10.6, 10.0, 0.0, -10.0, 10.0).v == 0.0  # within release distance: hold
    assert pl.update(-11.5, 10.0, 0.0, -10.0, 10.0).v > 0.0
