# Gains of controller:=pid (twbr_ros.controllers.pid), tuned for a 500 Hz loop with the default
# 50 N m per-wheel torque limit. Pitch gains are the thesis' (section 4.2); the thesis does not
# give the other loops' gains (its Table 3 is missing), these are ours.
pitch_kp: 5000.0     # [N m / rad] on (pitch - pitch setpoint); output u = tau_L + tau_R
pitch_ki: 2000.0     # [N m / (rad s)]
pitch_kd: 31.7       # [N m s / rad], on the measured pitch rate
velocity_kp: 0.2     # [rad / (m/s)] speed error -> pitch setpoint (lean forward to speed up)
velocity_ki: 0.05    # [rad / m]
velocity_kd: 0.0     # [rad s^2 / m]
yaw_kp: 0.05         # [N m / (rad/s)] yaw-rate error -> phi = d (tau_R - tau_L) / 2
yaw_ki: 0.2          # [N m / rad]
yaw_kd: 0.0
max_pitch: 0.12      # [rad] limit of the pitch setpoint
max_accel: 1.0       # [m/s^2] slew limit on the forward-speed setpoint
pitch_ref_tau: 0.5   # [s] low-pass time constant on the pitch setpoint
