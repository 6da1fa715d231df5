# Weights of controller:=lqr (twbr_ros.controllers.model_based.LQRController).
q_v: 1.0            # (m/s)^-2 speed error
q_alpha: 100.0      # rad^-2
q_alpha_dot: 1.0
q_int_v: 0.5        # integral of the speed error
r_u: 0.01           # (N m)^-2 on u = tau_L + tau_R
q_yaw_rate: 1.0
q_int_yaw: 2.0
r_phi: 1.0
