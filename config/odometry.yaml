# Defaults of twbr-odometry (twbr_ros.nodes.odometry); `twbr-odometry --help` lists them.
odometry:
  ros__parameters:
    yaw_source: gyro          # gyro | wheels | imu_orientation
    publish_rate: 50.0        # [Hz] odom rate (by sample stamps)
    robot_file: ""            # robot.yaml for wheel radius and separation ("" = installed)
    odom_frame: odom
    base_frame: base_link
    left_joint: left_wheel_joint
    right_joint: right_wheel_joint
