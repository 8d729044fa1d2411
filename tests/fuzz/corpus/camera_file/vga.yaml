alpha_x: 800
alpha_y: 800
skew: 0
x0: 320
y0: 240
width: 640
height: 480
