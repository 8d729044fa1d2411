alpha_x: 800
alpha_x: 700
