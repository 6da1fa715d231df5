name: navigate_impulse
description: >-
  The navigate scenario (origin to (-10, 10)) driven through the thesis' impulse train: alternating
  pushes every 1 s from t = 1 s, 5 % wide, 25 N rising by 25 N to 225 N (then 225 N each).
duration: 30.0
controller: hsmc
nodes:
  plant: {}
  odometry: {}
  planner:
    target: fixed
    goal_x: -10.0
    goal_y: 10.0
  controller: {}
  disturbance:
    profile: impulse
expect:
  reach: 0.25
