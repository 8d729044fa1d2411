name: ch6-noise-5px
description: "Ch. 6 tracking noise (6.31): 5 px, current (-0.6, -0.2, -0.2) m/s, 5000 periods"
preset: ch6-run2
noise:
  sigma_pix: 5.0
duration: 1000.0
