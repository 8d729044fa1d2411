name: angus-profile-current
description: "ANGUS 003 on ideal points 20 m down in a depth-varying shelf current with a semi-diurnal tide (M2 + S2) and slow variation per layer"
current:
  model: profile
  file: shelf-profile           # data/currents/shelf-profile.csv
  station_depth_m: 20
  variation: {tau_s: 180, sd: 0.02}
  tide:
    flood_azimuth_deg: 30
    ebb_azimuth_deg: 210
    constituents:
      - {name: M2, amplitude_mps: 0.15, phase_deg: 0, period_h: 12.4206}
      - {name: S2, amplitude_mps: 0.05, phase_deg: 30, period_h: 12.0}
