name: ch7-gt-pid-unsaturated
description: "Ch. 7 ground-truth PID without thruster saturation (A5: 374 N of sway drag against 250 N of thrust)"
preset: ch7-gt-pid
control:
  saturation: false
