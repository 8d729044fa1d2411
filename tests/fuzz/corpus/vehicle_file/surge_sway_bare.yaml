model: surge_sway
name: ANGUS 003 (surge/sway)
description: ANGUS 003 reduced two-d.o.f. model, thesis table 7.1
M11: 1800
M22: 2200
B11: -350
B22: -680
D_u: 0.6
D_v: 0.6
a1: 500
a2: 200
a3: 250
