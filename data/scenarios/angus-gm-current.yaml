name: angus-gm-current
description: "Run 2 (ideal points) under a Gauss-Markov current around its constant (-0.6, -0.2, -0.2) m/s: speed 0.66 +- 0.05 m/s, direction +- 10 deg (azimuth) and +- 3 deg (elevation)"
preset: ch6-run2
current:
  model: gauss-markov
  # Run 2's current (-0.6, -0.2, -0.2) m/s: speed 0.663 m/s, azimuth -161.57 deg, elevation -17.55 deg.
  speed: {mean: 0.663, tau_s: 120, sd: 0.05, min: 0.0, max: 0.9}
  azimuth_deg: {mean: -161.57, tau_s: 300, sd: 10}
  elevation_deg: {mean: -17.55, tau_s: 300, sd: 3}
