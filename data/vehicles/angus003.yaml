# ANGUS 003 work-class ROV (Ocean Systems Laboratory, Heriot-Watt University), six-d.o.f.
# model of thesis eq. (2.31); numerical values from thesis appendix A, identified in a test tank
# with a planar motion mechanism.
#
#   M nu_dot = B(nu) [nu~_i (|nu~_i| + D_i)] + C(nu) + g(eta) + E(nu) U + F(nu) |U|
#
# nu = [u v w p q r] (body, m/s, rad/s), U = [port, starboard, gamma, alpha] in [-1, 1].
# Matrices are lists of rows. Velocity-dependent matrices are split into constant parts and
# coefficients of the absolute body velocities (SPEC A13):
#   B(nu) = B0 + sgn(u) B_sign_u       (sgn(0) = 0)
#   E(nu) = E0 + u E_u + v E_v + r E_r,   F(nu) = F0 + u F_u + v F_v + r F_r
# C(nu) (2.34) is computed from M; g(eta) (2.32) from W, B, H.
model: six_dof
name: ANGUS 003
description: ANGUS 003 ROV, thesis appendix A (six-d.o.f. model, eq. 2.31)

# Mass matrix, rigid body plus added mass (kg, kg m^2). Not symmetric as identified:
# M(2,4) = -35 but M(4,2) = -30; M(3,1) = 80 but M(1,3) = 0.
M:
  - [1800,    0,    0,   0,   50,   0]
  - [   0, 2200,    0, -35,    0, 110]
  - [  80,    0, 3200,   0,  -50,   0]
  - [   0,  -30,    0, 600,    0,  15]
  - [  50,    0,  -50,   0,  850,   0]
  - [   0,  110,    0,  15,    0, 750]

# Drag matrix B(nu) (appendix A) without its one velocity-dependent entry B(3,1) = 30 u/|u|.
B0:
  - [-350,    0,     0,    0,   35,    0]
  - [   0, -680,     0,  -60,    0,  160]
  - [   0,    0, -1300,    0,  -33,    0]
  - [   0,  -60,     0, -300,    0,   20]
  - [  35,    0,   -33,    0, -550,    0]
  - [   0,  140,     0,    5,    0, -450]

# B(3,1) = 30 u/|u| (appendix A): coefficient of sgn(u).
B_sign_u:
  - [ 0, 0, 0, 0, 0, 0]
  - [ 0, 0, 0, 0, 0, 0]
  - [30, 0, 0, 0, 0, 0]
  - [ 0, 0, 0, 0, 0, 0]
  - [ 0, 0, 0, 0, 0, 0]
  - [ 0, 0, 0, 0, 0, 0]

# Laminar-flow drag vector D^T = [D_u D_v D_w D_p D_q D_r] (appendix A).
D: [0.6, 0.6, 0.4, 1.2, 1.1, 0.6]

# Thrust matrix E(nu) (appendix A), constant part. Columns: port, starboard, gamma, alpha.
E0:
  - [250,  250,   0,   0]
  - [  0,    0, 250,   0]
  - [  0,    0,   0, 400]
  - [  0,    0, -15,   0]
  - [ 25,   25,   0,  15]
  - [100, -100,   0,   0]
# E(1,4) = 70 u
E_u:
  - [0, 0, 0, 70]
  - [0, 0, 0,  0]
  - [0, 0, 0,  0]
  - [0, 0, 0,  0]
  - [0, 0, 0,  0]
  - [0, 0, 0,  0]
# E(2,4) = 50 v
E_v:
  - [0, 0, 0,  0]
  - [0, 0, 0, 50]
  - [0, 0, 0,  0]
  - [0, 0, 0,  0]
  - [0, 0, 0,  0]
  - [0, 0, 0,  0]
# E(6,4) = 20 r
E_r:
  - [0, 0, 0,  0]
  - [0, 0, 0,  0]
  - [0, 0, 0,  0]
  - [0, 0, 0,  0]
  - [0, 0, 0,  0]
  - [0, 0, 0, 20]

# Thrust matrix F(nu) (appendix A), constant part, multiplying |U|: it makes the thrusters
# less efficient in reverse.
F0:
  - [100,  100, 0,  0]
  - [  0,    0, 0,  0]
  - [  0,    0, 0, 50]
  - [  0,    0, 0,  0]
  - [  5,    5, 0,  0]
  - [ 40,  -40, 0,  0]
# F(1,4) = -340 u
F_u:
  - [0, 0, 0, -340]
  - [0, 0, 0,    0]
  - [0, 0, 0,    0]
  - [0, 0, 0,    0]
  - [0, 0, 0,    0]
  - [0, 0, 0,    0]
# F(2,4) = -250 v
F_v:
  - [0, 0, 0,    0]
  - [0, 0, 0, -250]
  - [0, 0, 0,    0]
  - [0, 0, 0,    0]
  - [0, 0, 0,    0]
  - [0, 0, 0,    0]
# F(6,4) = -100 r
F_r:
  - [0, 0, 0,    0]
  - [0, 0, 0,    0]
  - [0, 0, 0,    0]
  - [0, 0, 0,    0]
  - [0, 0, 0,    0]
  - [0, 0, 0, -100]

# Hydrostatics (appendix A): weight W = 6027 N (dry mass 615 kg), buoyancy B = 6031 N, so the
# vehicle is 4 N positively buoyant; metacentric height H = 0.165 m (eq. 2.32).
W: 6027
B: 6031
H: 0.165
