# Gains of controller:=hsmc (twbr_ros.controllers.model_based.HSMCController): thesis Table 4.
lambda1: 5.0          # thesis Table 4: 1.8 (see lambda2)
lambda2: 3.0          # thesis Table 4: 5.5. With (a, lambda1, lambda2) = (2.225, 1.8, 5.5) the motion on S = 0 is unstable on this model
                     # (zero-dynamics eigenvalues 0.85 +- 2.8j, `twbr_ros.controllers.model_based.sliding_zero_dynamics`); (0.5, 5, 3) places them at -3.7 +- 4.6j and -8.3
lambda3: 60.0
a: 0.5               # thesis Table 4: 2.225 (see lambda2)
eta1: 0.8
eta2: 0.1           # thesis Table 4 lists it; the yaw switch uses k2 (eq. 103)
k1: -0.3
k2: 2.0
boundary_layer: 0.0 # 0 = sign() as in the thesis; > 0: sat(s / boundary_layer) against chattering
mass_min: 1.0       # [kg] design bounds on the body mass (thesis section 6.2)
mass_max: 10.0
max_pitch: 0.5      # [rad] (unused by the law; kept for symmetry with pid)
