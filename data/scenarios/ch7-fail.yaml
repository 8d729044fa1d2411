name: ch7-fail
description: "Ch. 7 failure case (7.3.3): current (0, -0.2) m/s against a proportional-only sway loop too weak to hold the view"
preset: ch7-vs-1
current: [0.0, -0.2, 0.0]
tracker:
  levels: 3                  # the pyramid follows the first seconds' motion, so features leave by the image edge
control:
  # Sway on proportional action alone, at half ch7-vs-1's gain: the current's drag then needs an offset
  # beyond half the image's sway-wise span (0.36 m at 1.1 m), so the features leave one after another.
  Kp: [1.0, 1.0, 0, 0, 0, 0]
  Ki: [0.01, 0.0, 0, 0, 0, 0]
