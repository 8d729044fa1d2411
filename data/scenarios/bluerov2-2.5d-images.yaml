name: bluerov2-2.5d-images
description: "BlueROV2 Heavy (8 T200, 6 d.o.f.), fully actuated 2 1/2 D law (2.5d-6dof) on rendered images of gravel 3 m below, tracker in the loop, current (-0.2, -0.1, -0.1) m/s"
preset: bluerov2-points
sensor: images
seabed:
  type: gravel
  distance: 3.0
  lamp_percent: 60.0
  exposure_gain: 10.0       # as angus-2.5d-images: the same seabed, lamp and exposure
tracker:
  window: 21
  levels: 3
image:
  bounded: true
duration: 300.0
