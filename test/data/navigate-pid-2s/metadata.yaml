rosbag2_bagfile_information:
  version: 9
  storage_identifier: mcap
  duration:
    nanoseconds: 2000000000
  starting_time:
    nanoseconds_since_epoch: 0
  message_count: 3733
  topics_with_message_count:
  - topic_metadata:
      name: /clock
      type: rosgraph_msgs/msg/Clock
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 202
  - topic_metadata:
      name: /cmd_vel
      type: geometry_msgs/msg/TwistStamped
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 0
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 101
  - topic_metadata:
      name: /diagnostics
      type: diagnostic_msgs/msg/DiagnosticArray
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 0
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 17
  - topic_metadata:
      name: /disturbance
      type: geometry_msgs/msg/WrenchStamped
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 0
  - topic_metadata:
      name: /goal_pose
      type: geometry_msgs/msg/PoseStamped
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 0
  - topic_metadata:
      name: /ground_truth/odom
      type: nav_msgs/msg/Odometry
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 202
  - topic_metadata:
      name: /imu
      type: sensor_msgs/msg/Imu
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 1002
  - topic_metadata:
      name: /joint_command
      type: sensor_msgs/msg/JointState
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 0
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 1001
  - topic_metadata:
      name: /joint_states
      type: sensor_msgs/msg/JointState
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 0
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 1002
  - topic_metadata:
      name: /odom
      type: nav_msgs/msg/Odometry
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 10
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 101
  - topic_metadata:
      name: /parameter_events
      type: rcl_interfaces/msg/ParameterEvent
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 0
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      - history: keep_last
        depth: 0
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 0
  - topic_metadata:
      name: /planner/target
      type: geometry_msgs/msg/PointStamped
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 0
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 101
  - topic_metadata:
      name: /rosout
      type: rcl_interfaces/msg/Log
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 0
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      - history: keep_last
        depth: 0
        reliability: reliable
        durability: transient_local
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 4
  - topic_metadata:
      name: /twbr_run/ready
      type: std_msgs/msg/Empty
      serialization_format: cdr
      offered_qos_profiles:
      - history: keep_last
        depth: 0
        reliability: reliable
        durability: volatile
        deadline:
          sec: 2147483647
          nsec: 4294967295
        lifespan:
          sec: 2147483647
          nsec: 4294967295
        liveliness: automatic
        liveliness_lease_duration:
          sec: 2147483647
          nsec: 4294967295
        avoid_ros_namespace_conventions: false
      type_description_hash: ''
    message_count: 0
  compression_format: ''
  compression_mode: ''
  relative_file_paths:
  - bag_0.mcap
  files:
  - path: bag_0.mcap
    starting_time:
      nanoseconds_since_epoch: 0
    duration:
      nanoseconds: 2000000000
    message_count: 3733
  custom_data:
    lost_messages: '0'
  ros_distro: jazzy
