name: navigate
description: >-
  Thesis Figs. 24-25. From the origin to the stationary target (-10, 10) with no disturbance; the
  APF planner sets speed and yaw-rate setpoints from odometry.
duration: 30.0
controller: pid
nodes:
  plant: {}
  odometry: {}
  planner:
    target: fixed
    goal_x: -10.0
    goal_y: 10.0
  controller: {}
expect:
  reach: 0.25        # [m] pass: within this distance of the target at some time
  max_pitch: 0.15    # [rad] pass: |pitch| below this throughout
