name: ch6-run3
description: "Ch. 6 run 3 (figs. 6.16-6.22): strong current (-0.9, -0.3, -0.3) m/s, perfect tracking"
current: [-0.9, -0.3, -0.3]
