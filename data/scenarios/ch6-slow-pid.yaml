name: ch6-slow-pid
description: "Ch. 6 'slow PID' on run 1 (figs. 6.23-6.25): surge gains 0.1 / 0 / 0.001"
preset: ch6-run1
control:
  Kp: [0.1, 4.0, 1.2, 0.0, 0.0, 0.5]
  Kd: [0.0, 6.0, 1.2, 0.0, 0.0, 3.0]
  Ki: [0.001, 0.2, 0.02, 0.0, 0.0, 0.01]
