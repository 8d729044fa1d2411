name: ch6-run1
description: "Ch. 6 run 1 (figs. 6.2-6.8): weak current (-0.2, -0.1, -0.1) m/s, perfect tracking"
current: [-0.2, -0.1, -0.1]
