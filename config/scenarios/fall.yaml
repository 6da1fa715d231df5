name: fall
description: >-
  The plant alone, released from a 0.05 rad forward lean with zero wheel torque: upright is
  unstable, so it must fall forward (the wheels recoil backwards).
duration: 2.0
nodes:
  plant:
    initial_pitch: 0.05
expect:
  fall: true
