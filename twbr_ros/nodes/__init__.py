"""rclpy nodes: thin classes that wire topics and parameters to the ROS-free core."""
