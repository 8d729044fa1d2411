name: bluerov2-points
description: "BlueROV2 Heavy (8 T200, 6 d.o.f.), fully actuated 2 1/2 D law (2.5d-6dof) on five ideal points 3 m below, current (-0.2, -0.1, -0.1) m/s"
vehicle: bluerov2-heavy
camera: bluerov2-lowlight
current: [-0.2, -0.1, -0.1]
control:
  scheme: 2.5d-6dof
  # Per-axis gains of the body wrench in physical units (servo/wrench_law.hpp): x y z in N/m,
  # N s/m, N/(m s); roll pitch yaw in N m/rad, N m s/rad, N m/(rad s). Translation: about
  # M_ii (1 rad/s)^2 and 1.5 M_ii (1 rad/s) with M_ii = m + the added mass (19.9, 20.6, 32.2 kg),
  # slow against the 0.2 s period and its one-period delay. Roll and pitch: the restoring
  # stiffness z_B B = 1.3 N m/rad and I + M_A = 0.45, 0.37 kg m^2 give a free period of about
  # 3.7 s and almost no damping, and the 0.2 s delay, the hold and the differencing lag the
  # command by about 0.4 s: a stiffer K_P (2 N m/rad) rolls in a 5 deg limit cycle, so K_P is
  # small and K_D damps the free motion. The integral holds the current's drag and the
  # added-mass (Munk) pitch moment (Z_wdot - X_udot) u_r w_r, 0.25 N m here.
  Kp: [20.0, 20.0, 32.0, 0.5, 0.5, 0.6]
  Kd: [30.0, 30.0, 48.0, 0.8, 0.8, 0.9]
  Ki: [2.0, 2.0, 3.2, 0.1, 0.1, 0.06]
  dstar: 3.0
duration: 300.0
