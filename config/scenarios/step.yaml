name: step
description: >-
  Thesis Fig. 27. Balancing in place with a 5 N step push at the axle along the heading from
  t = 1 s. Thesis: all three controllers hold.
duration: 10.0
controller: hsmc
nodes:
  plant: {}
  controller: {}
  disturbance:
    profile: step
    step_magnitude: 5.0
    step_start: 1.0
expect:
  fall: false
