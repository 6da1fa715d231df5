name: mass
description: >-
  Robustness to the body mass (thesis section 6.2 designs HSMC for 1-10 kg): the plant's body
  mass is swept while every controller keeps the nominal 6.575 kg; each run is released from a
  0.05 rad lean with zero setpoints and must stay upright for 8 s. `twbr run mass` runs the
  nominal mass; `twbr matrix` runs the sweep.
duration: 8.0
controller: pid
nodes:
  plant:
    initial_pitch: 0.05
  controller: {}
sweep:
  body_mass: [1.0, 2.0, 4.0, 6.575, 8.0, 10.0]
expect:
  fall: false
