name: ramp
description: >-
  Thesis Fig. 28. Balancing in place with a push growing as F = 2t N (20 N at 10 s) at the axle
  along the heading. Thesis: PID holds; HSMC velocity diverges after ~4 s; DQN falls at ~20 N.
duration: 10.0
controller: hsmc
nodes:
  plant: {}
  controller: {}
  disturbance:
    profile: ramp
    ramp_slope: 2.0
    ramp_start: 0.0
    ramp_cap: 20.0
expect:
  fall: false
