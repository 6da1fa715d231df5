name: impulse
description: >-
  Thesis section 4.3 / Fig. 26. Balancing in place (zero setpoints) under alternating impulses at
  the axle along the heading: every 1 s from t = 1 s, 5 % of the period wide, 25 N rising by 25 N
  up to 225 N. Thesis: PID rejects 50 N and falls at 75 N (t = 3 s); DQN falls at 100 N; HSMC
  rejects all.
duration: 10.0
controller: hsmc
nodes:
  plant: {}
  controller: {}
  disturbance:
    profile: impulse
    impulse_period: 1.0
    impulse_width: 0.05
    impulse_first: 25.0
    impulse_increment: 25.0
    impulse_alternate: true
    impulse_cap: 225.0
    impulse_start: 1.0
expect:
  fall: false
