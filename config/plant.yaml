# Defaults of twbr-plant (twbr_ros.nodes.plant). Every key is declared with its range and meaning:
# run `twbr-plant --help` to list them.
plant:
  ros__parameters:
    mode: realtime              # realtime | lockstep (DESIGN §7)
    model: nonlinear            # nonlinear | linearized (thesis eqs. 49-53)
    robot_file: ""              # robot.yaml to load ("" = the installed config/robot.yaml)
    body_mass: -1.0             # [kg] override of the body mass m; -1 keeps robot_file's value
    friction: -1.0              # [N m s/rad] override of mu; -1 keeps robot_file's value
    initial_pitch: 0.0          # [rad], > 0 leans forward
    initial_x: 0.0              # [m]
    initial_y: 0.0              # [m]
    initial_yaw: 0.0            # [rad]
    physics_rate: 2000.0        # [Hz] RK4 substep rate
    sensor_rate: 500.0          # [Hz] imu and joint_states rate (= lockstep step rate)
    ground_truth_rate: 100.0    # [Hz] ground_truth/odom rate (a divisor of sensor_rate is exact)
    clock_rate: 100.0           # [Hz] lockstep /clock rate; every message still carries its exact stamp
    torque_limit: 50.0          # [N m] per wheel; 0 = no limit
    command_timeout: 0.1        # [s] a command older than this means zero torque
    fall_limit: 1.0             # [rad] |pitch| past this is a fall (the body then lies still)
    imu_height: 0.0             # [m] IMU mount point on the body axis above the axle
    imu_gyro_noise: 0.0         # [rad/s] gyro white-noise std
    imu_accel_noise: 0.0        # [m/s^2] accelerometer white-noise std
    imu_orientation_noise: 0.0  # [rad] pitch and yaw white-noise std
    seed: 0                     # noise seed
    lockstep_timeout: 1.0       # [s wall] lockstep wait for inputs before a deadline miss
    wait_for_publishers: [""]   # lockstep: topics that must have a publisher before t = 0
    wait_for_subscribers: [""]  # lockstep: topics that must have a subscriber before t = 0
    max_sim_time: 0.0           # [s] lockstep: stop stepping at this sim time (0 = run forever)
    diagnostics_period: 1.0     # [s] /diagnostics period (sim time in lockstep)
    base_frame: base_link
    odom_frame: odom
    left_joint: left_wheel_joint
    right_joint: right_wheel_joint
