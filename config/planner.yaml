# Defaults of twbr-planner (twbr_ros.nodes.planner): thesis Table 2. `twbr-planner --help` lists them.
planner:
  ros__parameters:
    goal_x: -10.0               # [m] in odom (a goal_pose message replaces it)
    goal_y: 10.0                # [m]
    target: fixed               # fixed | circle (a target moving on a circle)
    circle_center: [0.0, 0.0]   # [m]
    circle_radius: 5.0          # [m]
    circle_speed: 0.1           # [rad/s] angular speed, > 0 counter-clockwise
    circle_phase: 0.0           # [rad] angle of the target at t = 0
    rho_x: 0.5                  # [m] paraboloidal/conical switch distance
    k2_x: 1.5                   # [m/s] max forward speed (k1_x = k2_x / rho_x = 3)
    rho_theta: 0.0872664626     # [rad] 5 deg
    k2_theta: 0.7853981634      # [rad/s] max yaw rate, 45 deg/s (k1 = 9)
    obstacles: [0.0]            # flat [x, y, radius, x, y, radius, ...] [m]; [0.0] = none
    influence: 1.0              # [m] repulsion range beyond an obstacle's surface
    k_rep: 1.0                  # repulsive gain
    vortex: true                # tangential field around obstacles (local-minimum remedy)
    goal_tolerance: 0.25        # [m] within this: goal reached, stop
    release_distance: 1.0       # [m] drive again once this far from a reached goal
    brake_decel: 0.5            # [m/s^2] speed cap sqrt(2 a d) near the goal (0 = off; thesis: off)
    align_speed: false          # scale the speed by max(cos(yaw error), 0)
    stamped: false              # publish geometry_msgs/TwistStamped (stamp = the odom it answers)
