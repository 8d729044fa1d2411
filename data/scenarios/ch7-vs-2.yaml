name: ch7-vs-2
description: "Ch. 7 2-D visual servoing on the emulated rig, rendered gravel 1.1 m below, current (-0.3, -0.1) m/s"
vehicle: angus003-reduced
plant: rig
sensor: images
seabed:
  type: gravel
  distance: 1.1
tracker:
  features: 20
  window: 13
  selection_block: 13        # the thesis's selection: G scored over the window, no bucketing
  grid: 0
  levels: 1
  photometric: false         # the thesis's tracker: frame to frame, no normalisation, X84 on one frame
  reference: false
  x84_frames: 1
  relocalise: false          # the thesis has neither relocalisation nor re-acquisition: a run that
  reacquire: false           # loses its features stops
  min_inliers: 4             # the thesis's minimum of four correspondences (R5.4)
image:
  bounded: true
current: [-0.3, -0.1, 0.0]
control:
  scheme: 2d-cog
  Kp: [1.0, 2.0, 0, 0, 0, 0]
  Kd: [2.0, 2.0, 0, 0, 0, 0]
  Ki: [0.01, 0.01, 0, 0, 0, 0]
  Zg_star: 1.1
  dstar: 1.1
duration: 300.0
