name: ch7-fail
description: "Ch. 7 failure case (7.3.3): current (0, -0.2) m/s over a bottom textured only near the image's sway-wise edges"
preset: ch7-vs-1
current: [0.0, -0.2, 0.0]
seabed:
  clear_half_width: 0.31     # the image spans y = -0.34 .. +0.38 m at 1.1 m: texture only in its outer 3-7 cm
