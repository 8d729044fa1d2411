seabed: {type: gravel, seed: 3, distance_m: 1.1, slope_deg: 10, slope_azimuth_deg: 30, texel_m: 0.001, tile_texels_log2: 8}
lamp: {level_percent: 50, power_w: 150, position_m: [0.1, 0, 0], beam_exponent: 2}
water: {attenuation_per_m: 0.3, veiling_fraction: 0.1}
sensor: {noise: true, seed: 2, gain_dn: 260, electrons_per_dn: 40, read_noise_dn: 0.8, vignetting_exponent: 4}
marine_snow: {enabled: true, seed: 1, density_per_m3: 100, radius_min_m: 0.001, radius_max_m: 0.002, drift_m_s: [0, 0, 0.01]}
trajectory:
  start: {x_m: 0, y_m: 0, z_m: 0, roll_deg: 0, pitch_deg: 0, yaw_deg: 0}
  speed_m_s: 0.1
  angle_deg: 45
  amplitude_m: 0.2
  frames: 20
  frame_rate_hz: 5
