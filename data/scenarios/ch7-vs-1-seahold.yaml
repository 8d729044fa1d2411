name: ch7-vs-1-seahold
description: "ch7-vs-1 (emulated rig, 2-D law, rendered gravel 1.1 m below) with seahold's perception instead of the thesis's tracker: 60 spread features, 3 pyramid levels, registration against the reference windows with photometric normalisation, re-acquisition and relocalisation"
preset: ch7-vs-1
tracker:                     # the defaults of data/scenarios/defaults.yaml, which ch7-vs-1 pins to the thesis's
  features: 60
  window: 21
  selection_block: 5
  grid: 4
  levels: 3
  photometric: true
  reference: true
  x84_frames: 3
  relocalise: true
  reacquire: true
