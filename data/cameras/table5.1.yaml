# Underwater calibration of the Mariscope "Micro" camera, thesis table 5.1 (pinhole model (4.8)).
# Data sheet (appendix B): 1/3" CCD, 4.48 mm lens, 48 deg viewing angle in water.
alpha_x: 801.6   # px
alpha_y: 787.0   # px
skew: 0.0
x0: 292.1        # px
y0: 242.6        # px
width: 512
height: 512
