name: balance
description: >-
  Plant and controller only: released from a 0.05 rad forward lean, the controller must catch the
  robot and hold it upright in place for 10 s (no planner, zero setpoints).
duration: 10.0
controller: pid
nodes:
  plant:
    initial_pitch: 0.05
  controller: {}
expect:
  max_pitch: 0.15
