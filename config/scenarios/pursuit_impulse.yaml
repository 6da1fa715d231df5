name: pursuit_impulse
description: >-
  Thesis Fig. 29: the pursuit scenario (target on a 5 m circle at 0.1 rad/s) under the impulse
  train (alternating, every 1 s from t = 1 s, 5 % wide, 25 N rising by 25 N to 225 N).
duration: 40.0
controller: hsmc
nodes:
  plant: {}
  odometry: {}
  planner:
    target: circle
    circle_center: [0.0, 0.0]
    circle_radius: 5.0
    circle_speed: 0.1
    circle_phase: 0.0
    release_distance: 0.25
  controller: {}
  disturbance:
    profile: impulse
expect:
  reach: 0.5
