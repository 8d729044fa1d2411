# Every scenario key seahold knows, with its default value. A scenario file or a preset gives
# only the keys it changes; `seahold run` merges: these defaults <- the named preset chain <-
# the file <- --set key=value. A key that is not listed here is refused.
name: default
description: "ANGUS 003, 2 1/2 D servoing on five ideal points, current (-0.2, -0.1, -0.1) m/s"
preset: null                 # the preset this scenario builds on (a name from data/scenarios)
vehicle: angus003            # a name from data/vehicles or a path to a vehicle file
sign_velocity: null          # absolute | relative: the surge velocity of a six-d.o.f. model's sign terms
                             # (B(3,1) = 30 u/|u|, A13); null: the vehicle file's (absolute, the printed model)
sign_smoothing_mps: null     # > 0: the sign smoothed to tanh(u / this); 0: exact; null: the vehicle file's
camera: table5.1             # a name from data/cameras or a path to a camera file (width, height 16 to 8192 px)
plant: vehicle               # vehicle: the model alone | rig: the model carried by the emulated Cartesian rig (ch. 3)
rig:
  file: portal               # a name from data/rigs or a path to a rig file
  jitter: false              # control-period jitter of the rig's file (R2.4: mean 213 ms, s.d. 115 ms)
sensor: points               # points: ideal projection of target.points (ch. 6) | images: rendered seabed + tracker
seabed:                      # the rendered scene (sensor: images)
  type: gravel               # gravel | concrete_bottom | concrete_block | hose_pipe | image
  seed: 7
  distance: 3.0              # m below the camera at the start, (0, 1000]
  slope_deg: 0.0
  lamp_percent: 50.0         # the 150 W lamp's level (ch. 5)
  exposure_gain: 1.0         # (0, 1000]: sensor gain relative to the 1.1 m set-up (the camera's automatic exposure, app. B)
  sensor_noise: true         # shot + read noise and 8-bit quantisation
  marine_snow: false
  texture_image: ""          # type image: a PNG, JPEG, BMP or PNM picture of at most 64 Mpixel (default data/textures/gravel.png)
  texture_size: 0.6          # type image: ground size of the picture's side, m, (0, 100]
  clear_half_width: 0.0      # > 0: the texture is erased (flat mean albedo) where |y| < this, m: a bottom
                             # textured only near the image's sway-wise edges (the ch. 7 failure, 7.3.3)
tracker:                     # the feature tracker (sensor: images)
  features: 60               # N of R4.1, [4, 1000]; the thesis's 20 in the ch7-* presets
  window: 21                 # odd tracking window, 7..25 px (R4.4)
  levels: 3                  # pyramid levels, 1..6 (R4.5; 1 = the thesis's single-resolution tracker)
  selection_block: 5         # odd Shi-Tomasi scoring block, 3..window px; the window's lambda_min is only an acceptance test
  min_distance: 10.0         # px between two selected features, [0, 1000]
  grid: 4                    # 0..64; 0: off; > 0: at most ceil(features / grid^2) features in each cell of a grid x grid bucketing
  x84: true
  photometric: true          # gain + offset per window (R4.6); false = the thesis's tracker
  reference: true            # register each feature against its first-frame window (no drift); false = frame to frame (the thesis)
  x84_frames: 3              # 1..1000 consecutive X84 outlier frames before a feature is dropped (1 = the thesis)
  reacquire: true            # add features where coverage is thin when fewer than reacquire_below are tracked
  reacquire_below: 30        # 1..tracker.features
  relocalise: true           # tracking lost (< 4 features): SIFT/ORB matching of the frame against the desired image, RANSAC
  relocalise_after: 1.0      # s, [0, 1e6]: also relocalise when no estimate was accepted for this long (a drop-out,
                             # a frozen camera, refused periods: the vehicle may have left the tracker's basin,
                             # and features tracked from the stale frame lock onto the wrong texture); 0: only when lost
  relocalise_method: sift    # sift | orb (tracking/relocaliser.hpp)
  # The homography quality gate (geometry/homography_quality.hpp): a refused homography is a
  # no_estimate period, its command held as for a dropped frame.
  min_inliers: 6             # [4, 1000]: fewer RANSAC inliers is too_few_inliers
  min_hull_fraction: 0.005   # (0, 1): the inliers' convex hull / image area, below it too_little_spread
  max_condition: 1.0e5       # (1, 1e12]: condition number of the normalised DLT system, above it ill_conditioned
video: false                 # write camera.mp4 with tracked, desired and lost features (sensor: images)
image:
  bounded: false             # false: infinite image plane (the thesis's ch. 6 simulations)
  margin_px: 0               # a point this close to the border counts as out of view
target:
  # Target points in the desired camera frame (= body frame at the start, A3), metres.
  points: [[0.25, 0.25, 3.0], [0.25, -0.25, 3.0], [-0.25, -0.25, 3.0], [-0.25, 0.25, 3.0], [0.5, 0.1, 3.0]]
  slope_deg: 0.0             # (6.30): points rotated about the camera Y axis by this angle
  slope_centre_z: 3.0        # ... after being put in Z = 0, then moved to Z = slope_centre_z
current: [-0.2, -0.1, -0.1]  # sea current in the Earth frame (X_c, Y_c, Z_c), m/s (2.28), constant; or a map:
  #   {model: step, from: [..], to: [..], start: s} | {model: ramp, from, to, start, duration}
  #   {model: gauss-markov, speed: GM, azimuth_deg: GM, elevation_deg: GM}, GM = {mean, tau_s, sd, min, max}
  #   {model: profile, file: CSV (data/currents), station_depth_m, variation: {tau_s, sd},
  #    tide: {flood_azimuth_deg, ebb_azimuth_deg, constituents: [{name, amplitude_mps, phase_deg, period_h}]}}
  # (io/current_reader.hpp; presets angus-gm-current, angus-profile-current)
initial:
  eta: [0, 0, 0, 0, 0, 0]    # x y z (m), roll pitch yaw (deg)
  nu: [0, 0, 0, 0, 0, 0]     # u v w (m/s), p q r (deg/s)
control:
  # 2.5d | 2.5d-tilt-compensated | 2.5d-full (6.19) | 2d-cog (7.6) | gt-pid (7.1) | ibvs (1.9)
  # | 2.5d-6dof (a fully actuated vehicle: the full task (6.14) to a body wrench, servo/wrench_law.hpp)
  # The 2-D schemes use the first two entries of Kp, Kd, Ki (surge x, sway y); 2.5d-6dof reads them
  # as per-axis gains in physical units (N/m, N m/rad; N s/m ...; preset bluerov2-points).
  scheme: 2.5d
  Ts: 0.2                    # control period, s (R5.6)
  delay: 1                   # periods from image to command (A13)
  lambda: 1.0                # (6.26), A2
  Kp: [6.0, 4.0, 1.2, 0.0, 0.0, 0.5]
  Kd: [6.0, 6.0, 1.2, 0.0, 0.0, 3.0]
  Ki: [0.1, 0.2, 0.02, 0.0, 0.0, 0.01]
  dstar: 3.0                 # the law's estimate of the desired plane distance d*, m
  Zg_star: 1.1               # 2d-cog: depth of the features' centre of gravity at the start (7.7), m
  controlled_point: 0        # index of the target point used in the task (6.14)
  saturation: true           # thruster saturation to [-1, 1] (A1)
  integral_limit: null       # optional clamp on |integral of e| per component (anti-windup)
  # 2.5d-6dof only: an autopilot's inner roll/pitch loop from the IMU (sim/attitude_hold.hpp),
  # e.g. {rate_hz: 50, Kp: [13, 13], Kd: [3, 3]} (roll, pitch; N m/rad, N m s/rad); null: none
  attitude_hold: null
  estimator: dlt             # dlt | ransac (R3.6)
noise:
  sigma_pix: 0.0             # tracking noise of (6.31), pixels: sigma_m = sigma_pix * d* / 800
  per_point: false           # false: one draw per period shared by all points, as (6.31) prints
  quantise_px: false         # round image points to whole pixels (A6)
duration: 600.0              # simulated seconds, at least one control period
integration_step: 0.02       # RK4 step, s, >= 1e-5 and at most 10^4 steps per control period: |lambda h| < 0.06 for ANGUS (vehicle/propagator.hpp); run 2 agrees with 5 ms to 0.1 mm
hold_radius: 2.0             # beyond this distance from the start the vehicle is lost (A4), m
settle_window: 100.0         # the final window over which "held" is judged (A4), s
settle_dwell: 30.0           # a settling time counts only if the position then stays in the 1 cm band this long (A4), s
max_limit_cycle: 0.10        # held needs the peak-to-peak position of every axis over the final window within this, else oscillating (A4), m
seed: 1
sitl:                        # `seahold sitl` (ArduPilot's JSON SITL backend)
  channels: {}               # thruster name -> servo channel 1..32, e.g. {port: 1, starboard: 2, gamma: 3, alpha: 4};
                             # {} : the vehicle's thruster i on channel i + 1. PWM 1100..1900 us, neutral 1500 +- 25 us
                             # (sitl/channel_map.hpp); --set gives the whole map: --set 'sitl.channels={port: 2, ...}'
faults: []                   # faults injected into the loop, each {type, start (s), duration (s), severity},
                             # active for start <= t < start + duration; severity by type (default 1):
  # dropped_frames  no image: the sensor gives nothing (severity unused)
  # frozen_camera   the last frame repeated, so the same correspondences (severity unused)
  # jitter          control period max(h, N(213 ms, (115 ms x severity)^2)) on the rig and the vehicle (R2.4), severity in [0, 10]
  # lamp            lamp power x severity (>= 0; images only: refused with sensor: points, as are occluder and marine_snow)
  # occluder        a dark disc covering severity (0, 1] of the image area, drifting across (images only)
  # marine_snow     a burst of marine snow: 150 particles/m^3 x severity in (0, 10] (images only)
  # thruster_stuck  the port thruster held at severity in [-1, 1]
  # calibration     the estimator's focal lengths and principal point x (1 + severity), |severity| < 0.5;
  #                 the rendering/projection keep the true camera
  # dstar           the law's d* (2.5d, ibvs) and Z_g* (2d-cog) x severity (> 0)
  # On a missing or frozen image the loop holds its last safe command (the fresh demands through a 5 s
  # low-pass filter) and leaves the PID alone; timeseries.csv records fault and fresh_measurement.
