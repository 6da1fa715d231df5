# Gains of controller:=hsmc_adaptive: the hsmc gains (thesis Table 4, lambda2 as in hsmc.yaml) plus the adaptation.
lambda1: 1.8
lambda2: 0.5          # thesis Table 4: 5.5; on our model that falls 1.4 s after a 1 m/s speed step, 0.5 holds it
lambda3: 60.0
a: 2.225
eta1: 0.8
eta2: 0.1           # thesis Table 4 lists it; the yaw switch uses k2 (eq. 103)
k1: -0.3
k2: 2.0
boundary_layer: 0.0 # 0 = sign() as in the thesis; > 0: sat(s / boundary_layer) against chattering
mass_min: 1.0       # [kg] design bounds on the body mass (thesis section 6.2)
mass_max: 10.0
max_pitch: 0.5      # [rad] (unused by the law; kept for symmetry with pid)
# adaptive switching gain (controller:=hsmc_adaptive)
gamma: 5.0          # growth of eta per unit |S| and second
sigma: 0.5          # [1/s] relaxation back to eta1
eta_max: 20.0       # bound
