# Thesis Table 1 (J. Moritz, 2023), SI units. Loaded by twbr_ros.model.params.RobotParams.from_yaml;
# an unknown key, a wrong type or a non-positive value is an error naming the key.
body_mass: 6.575          # m [kg]
wheel_mass: 0.2121        # M [kg], each wheel
gravity: 9.81             # g [m/s^2]
com_height: 0.3895        # L [m], axle to body centre of mass
body_inertia: [1.128e-1, 1.248e-1, 4.641e-3]   # (Ix, Iy, Iz) [kg m^2]
wheel_inertia: [5.229e-3, 2.651e-4]            # (K, J) [kg m^2]: K about x and z, J about the axle
wheel_separation: 0.15    # d [m]
wheel_radius: 0.11        # r [m]
# Not given by the thesis: viscous friction on the wheel-to-body relative speed [N m s/rad].
# 0.01 is a small geared hub motor's order of magnitude; 0 makes the model conservative.
friction: 0.01
