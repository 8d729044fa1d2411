name: ch6-run2
description: "Ch. 6 run 2 (figs. 6.9-6.15): moderate current (-0.6, -0.2, -0.2) m/s, perfect tracking"
current: [-0.6, -0.2, -0.2]
