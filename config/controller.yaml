# Defaults of twbr-controller (twbr_ros.nodes.controller); `twbr-controller --help` lists them.
controller:
  ros__parameters:
    controller: pid             # the law, by registry name (read-only)
    gains_file: ""              # gains YAML ("" = installed config/<controller>.yaml)
    robot_file: ""              # nominal robot.yaml the law may use ("" = installed config/robot.yaml)
    torque_limit: 50.0          # [N m] per wheel; 0 = none
    cmd_vel_timeout: 0.5        # [s] an older cmd_vel means "hold still and balance"
    cmd_vel_stamped: false      # cmd_vel as geometry_msgs/TwistStamped instead of Twist
    lockstep_cmd_period: 0.0    # [s] lockstep: at multiples of this, wait for the cmd_vel stamped then (0 = never wait)
    sync: exact                 # exact: answer when imu and joint_states of one stamp arrived; imu: answer each imu with the latest joint_states
    output: joint_state         # joint_state (sensor_msgs/JointState) | float64_array (ros2_control forward command controller)
    expected_rate: 500.0        # [Hz] control rate the gains are tuned for (warn when the stamps say otherwise)
    left_joint: left_wheel_joint
    right_joint: right_wheel_joint
    diagnostics_period: 1.0     # [s]
