name: ch7-vs-3
description: Ch. 7 2-D visual servoing on the emulated rig, rendered gravel 1.1 m below, current (-0.1, -0.2) m/s
preset: ~
vehicle: angus003-reduced
sign_velocity: ~
sign_smoothing_mps: ~
camera: table5.1
plant: rig
rig:
  file: portal
  jitter: false
sensor: images
seabed:
  type: gravel
  seed: 7
  distance: 1.1
  slope_deg: 0.0
  lamp_percent: 50.0
  exposure_gain: 1.0
  sensor_noise: true
  marine_snow: false
  texture_image: ""
  texture_size: 0.6
  clear_half_width: 0.0
tracker:
  features: 20
  window: 13
  levels: 1
  selection_block: 13
  min_distance: 10.0
  grid: 0
  x84: true
  photometric: false
  reference: false
  x84_frames: 1
  reacquire: false
  reacquire_below: 30
  relocalise: false
  relocalise_method: sift
  min_inliers: 4
  min_hull_fraction: 0.005
  max_condition: 1.0e5
video: false
image:
  bounded: true
  margin_px: 0
target:
  points: [[0.25, 0.25, 3.0], [0.25, -0.25, 3.0], [-0.25, -0.25, 3.0], [-0.25, 0.25, 3.0], [0.5, 0.1, 3.0]]
  slope_deg: 0.0
  slope_centre_z: 3.0
current: [-0.1, -0.2, 0.0]
initial:
  eta: [0, 0, 0, 0, 0, 0]
  nu: [0, 0, 0, 0, 0, 0]
control:
  scheme: 2d-cog
  Ts: 0.2
  delay: 1
  lambda: 1.0
  Kp: [1.0, 2.0, 0, 0, 0, 0]
  Kd: [2.0, 2.0, 0, 0, 0, 0]
  Ki: [0.01, 0.01, 0, 0, 0, 0]
  dstar: 1.1
  Zg_star: 1.1
  controlled_point: 0
  saturation: true
  integral_limit: ~
  estimator: dlt
noise:
  sigma_pix: 0.0
  per_point: false
  quantise_px: false
duration: 300.0
integration_step: 0.02
hold_radius: 2.0
settle_window: 100.0
settle_dwell: 30.0
max_limit_cycle: 0.10
seed: 1
sitl:
  channels: {}
faults: []
