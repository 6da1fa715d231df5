name: pursuit
description: >-
  A target moving counter-clockwise on a 5 m circle around the origin at 0.1 rad/s (0.5 m/s),
  starting at (5, 0); the robot starts at the origin and pursues it (thesis section 6.4).
duration: 40.0
controller: pid
nodes:
  plant: {}
  odometry: {}
  planner:
    target: circle
    circle_center: [0.0, 0.0]
    circle_radius: 5.0
    circle_speed: 0.1
    circle_phase: 0.0
    release_distance: 0.25   # a moving target: chase it, never hold
  controller: {}
expect:
  reach: 0.5
  max_pitch: 0.15
