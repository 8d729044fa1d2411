name: ch7-vs-1-faults
description: "Ch. 7 run ch7-vs-1 with faults: no image for 10 s from t = 60 s, then the estimator's camera 10 % off for 20 s from t = 120 s"
preset: ch7-vs-1
faults:
  - {type: dropped_frames, start: 60, duration: 10}
  - {type: calibration, start: 120, duration: 20, severity: 0.1}
