name: ch6-run2-tilt-compensated
description: "Run 2 with the tilt-compensated 2 1/2 D task (A9): no station offset from roll/pitch"
preset: ch6-run2
control:
  scheme: 2.5d-tilt-compensated
