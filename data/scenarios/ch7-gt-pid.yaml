name: ch7-gt-pid
description: "Ch. 7 ground-truth PID (7.1, fig. 7.1) on the surge/sway model, current (-0.2, -0.5) m/s, saturated thrusters (A5)"
vehicle: angus003-reduced
current: [-0.2, -0.5, 0.0]
control:
  scheme: gt-pid
  Kp: [1.0, 4.0, 0, 0, 0, 0]
  Kd: [0.4, 0.4, 0, 0, 0, 0]
  Ki: [0.01, 0.02, 0, 0, 0, 0]
duration: 400.0
hold_radius: 5.0
