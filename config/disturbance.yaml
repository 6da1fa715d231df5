# Defaults of twbr-disturbance (twbr_ros.nodes.disturbance); `twbr-disturbance --help` lists them.
disturbance:
  ros__parameters:
    profile: none               # none | impulse | step | ramp | sine | csv
    frame: base_footprint       # wrench frame: base_footprint (horizontal, along the heading), base_link, odom
    direction: [1.0, 0.0, 0.0]  # force direction in that frame (normalized)
    height: 0.0                 # [m] application height on the body axis (0 = the axle, as in the thesis); adds the moment height x F (upright)
    trigger: imu                # imu: one wrench per sensor sample, stamped like it (lockstep-reproducible); timer: at `rate` on the node clock
    rate: 500.0                 # [Hz] with trigger:=timer
    impulse_period: 1.0         # [s]
    impulse_width: 0.05         # fraction of the period
    impulse_first: 25.0         # [N]
    impulse_increment: 25.0     # [N] added per impulse
    impulse_alternate: true     # alternate the sign
    impulse_cap: 225.0          # [N]
    impulse_start: 1.0          # [s]
    step_magnitude: 5.0         # [N]
    step_start: 1.0             # [s]
    ramp_slope: 2.0             # [N/s]
    ramp_start: 0.0             # [s]
    ramp_cap: 20.0              # [N]
    sine_amplitude: 5.0         # [N]
    sine_frequency: 0.5         # [Hz]
    csv_file: ""                # time,force rows
