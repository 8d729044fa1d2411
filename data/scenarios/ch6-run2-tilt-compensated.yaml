name: ch6-run2-tilt-compensated
description: "Run 2 with the tilt-compensated 2 1/2 D task (A9): no station offset from roll/pitch"
preset: ch6-run2
control:
  scheme: 2.5d-tilt-compensated
# The sign terms on the relative surge u~ = u - u_c (the flow through the thrusters): with the
# tilt-compensated task the vehicle rests with u near 0 and the printed model's B(3,1) u/|u|
# then switches the heave force by about 21.6 N at each zero crossing, a relay that rings the
# heave (85 mm peak to peak over 1800 s with `absolute`; none with `relative`).
sign_velocity: relative
