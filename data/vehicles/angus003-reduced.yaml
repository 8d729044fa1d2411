# ANGUS 003 reduced surge/sway model (thesis section 7.1, table 7.1), used in the chapter 7
# experiments on the Cartesian robot:
#   M11 u_dot = B11 (u - u_c)(|u - u_c| + D_u) + a1 beta + a2 |beta|
#   M22 v_dot = B22 (v - v_c)(|v - v_c| + D_v) + a3 gamma
# beta = (port + starboard)/2, gamma = lateral thruster, both in [-1, 1].
model: surge_sway
name: ANGUS 003 (surge/sway)
description: ANGUS 003 reduced two-d.o.f. model, thesis table 7.1

M11: 1800   # kg, surge mass (rigid body + added)
M22: 2200   # kg, sway mass
B11: -350   # N s^2/m^2, surge quadratic drag
B22: -680   # N s^2/m^2, sway quadratic drag
D_u: 0.6    # m/s, surge laminar drag term
D_v: 0.6    # m/s, sway laminar drag term
a1: 500     # N, back thrusters' efficiency (a1 + a2 = 700 N forward, a1 - a2 = 300 N reverse)
a2: 200     # N, asymmetry of the back thrusters (weaker in reverse)
a3: 250     # N, lateral thruster's efficiency
