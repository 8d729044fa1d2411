name: ch6-slope-75
description: "Ch. 6 target orientation (6.30): points rotated 75 deg about the camera Y axis, run 1 current"
preset: ch6-run1
target:
  slope_deg: 75
