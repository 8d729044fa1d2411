name: bluerov2-points-attitude-hold
description: "bluerov2-points with an autopilot's 50 Hz roll/pitch hold from the IMU (as ArduSub's stabilise mode), the visual law keeping x, y, z and yaw"
preset: bluerov2-points
control:
  # sim/attitude_hold.hpp. I + M_A = 0.449 (roll), 0.365 (pitch) kg m^2: K_P = 13 N m/rad and
  # K_D = 3 N m s/rad place the pitch poles near 6.3 rad/s with damping 0.66 (0.83 with the linear
  # pitch damping 0.8 N m s/rad) and the roll poles near 5.6 rad/s, 0.59: slow against the 50 Hz
  # loop (omega h = 0.13). K_I = 13 N m/(rad s) takes out the tilt a steady moment leaves (the
  # Munk moment of an oblique flow, about 1 N m at (-0.45, -0.3, -0.2) m/s) in about a second
  # (Routh: K_I < K_D (K_P + z_B B) / I = 117). The Munk moment (m_A,33 - m_A,11) U^2 overcomes
  # the pitch stiffness K_P + z_B B only above sqrt(14.3 / 12.32) = 1.08 m/s of relative flow,
  # beyond the 0.74 m/s surge capacity.
  attitude_hold: {rate_hz: 50, Kp: [13.0, 13.0], Kd: [3.0, 3.0], Ki: [13.0, 13.0]}
  # With roll and pitch held, the translation gains can be three times bluerov2-points' (about
  # M_ii (1.7 rad/s)^2, still slow against the 0.2 s period and its delay): at 0.9 of the surge
  # capacity the largest excursion is 0.82 m instead of 1.96 m.
  Kp: [60.0, 60.0, 96.0, 0.5, 0.5, 0.6]
  Kd: [60.0, 60.0, 96.0, 0.8, 0.8, 0.9]
  Ki: [6.0, 6.0, 9.6, 0.1, 0.1, 0.06]
