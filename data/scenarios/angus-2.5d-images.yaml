name: angus-2.5d-images
description: "ANGUS 003 (6 d.o.f.), 2 1/2 D law on rendered images of gravel 3 m below, tracker in the loop, current (-0.2, -0.1, -0.1) m/s"
sensor: images
seabed:
  type: gravel
  distance: 3.0
  lamp_percent: 60.0
  exposure_gain: 10.0       # (3 / 1.1)^2 fall-off and 3.8 m more water path at c = 0.15 1/m
tracker:
  window: 21
  levels: 3
image:
  bounded: true
current: [-0.2, -0.1, -0.1]
control:
  dstar: 3.0
duration: 600.0
