# The Ocean Systems Laboratory's portal robot of thesis chapter 3 (BERGER LAHR PR6/2 + H axis with
# an added Z axis, Galil DMC-1360 motion card), emulated in software. See rig_params.hpp for the
# model and rig_file.hpp for the schema.
#
# From the thesis (3.1.1, table 3.1):
#  - strokes X 3850 mm, Y 2770 mm, Z ~300 mm;
#  - X, Y: toothed belt, 100 mm per motor revolution; 0.1 mm per step (half-step mode,
#    1000 steps/rev); Z: 0.001 mm per step (table 3.1; the PL50 10:1 gearbox and 1 mm/rev lead
#    screw give 0.1 mm per motor revolution);
#  - up to 8 missed steps unreported (accuracy 0.8 mm X, Y);
#  - encoders 500 pulses/rev on two channels 90 deg apart: decoded in quadrature (x4, as the
#    Galil card does) that is 2000 counts/rev, 0.05 mm per count on X and Y.
# Not in the thesis, chosen here (see the reasons beside each value) so that the three thrust
# tests of 3.3.2 look like figs. 3.4-3.15: the robot's position within about 1 cm of the model's,
# its velocity lagging and overshooting at thrust reversal, more on X than on Y:
#  - profile accelerations: the model asks at most ~0.4 m/s^2 on X (full thrust from rest,
#    700 N / 1800 kg; full reverse at 0.8 m/s, (300 + 400) N / 1800 kg) and ~0.2 m/s^2 on Y.
#    X carries the whole gantry (Y beam, Z axis, camera): it is given 0.5 m/s^2, just above the
#    model's demand, Y 1.5 m/s^2;
#  - carriage coupling: X is the heavy, long-belt axis: omega_n = 8 rad/s, zeta = 0.3, a lag
#    of 2 zeta / omega_n = 75 ms and a lightly damped response ("the response time of the X-axis
#    was too slow, causing the Cartesian robot to overcompensate"); Y: 25 rad/s, zeta 0.5 (40 ms).
#    With these, the full surge test gives a largest X error of 8 mm (thesis: about 1 cm) and a
#    velocity overshoot of about 4 cm/s after the reversal; 0.8 m/s^2 and 12 rad/s halve the
#    error (4 mm), 0.45 m/s^2 and 6 rad/s double it (16 mm);
#  - slack: 1 mm of belt play on X, 0.6 mm on Y (the "mechanical slack" the thesis names as a
#    cause of the overshoot at reversal); inside the play the carriage coasts with friction;
#  - miss_probability: 2e-5 per step issued while accelerating, so that a 10 s test can lose a
#    step or two; never more than the 8 of table 3.1.
name: portal
description: OSL portal robot PR6/2 + H axis with Z axis over the 4 m x 3 m x 2 m tank (thesis ch. 3)
physics_step_s: 0.00025

axes:
  x:
    stroke_m: 3.850
    step_m: 0.0001
    travel_per_rev_m: 0.1
    encoder_counts_per_rev: 2000
    max_speed_mps: 1.5
    acceleration_mps2: 0.5
    deceleration_mps2: 0.5
    natural_frequency_radps: 8
    damping_ratio: 0.3
    slack_m: 0.001
    free_damping_per_s: 2.0
    miss_probability: 2.0e-5
    max_missed_steps: 8
  y:
    stroke_m: 2.770
    step_m: 0.0001
    travel_per_rev_m: 0.1
    encoder_counts_per_rev: 2000
    max_speed_mps: 1.5
    acceleration_mps2: 1.5
    deceleration_mps2: 1.5
    natural_frequency_radps: 25
    damping_ratio: 0.5
    slack_m: 0.0006
    free_damping_per_s: 2.0
    miss_probability: 2.0e-5
    max_missed_steps: 8
  z:
    stroke_m: 0.300
    step_m: 0.000001
    travel_per_rev_m: 0.0001
    encoder_counts_per_rev: 2000
    # Slow dynamics of the geared lead screw (3.1.1: the Z axis "could not be used to emulate a
    # vertical motion"): 10 mm/s at most.
    max_speed_mps: 0.01
    acceleration_mps2: 0.05
    deceleration_mps2: 0.05
    natural_frequency_radps: 60
    damping_ratio: 0.9
    slack_m: 0.0
    free_damping_per_s: 5.0
    miss_probability: 0.0
    max_missed_steps: 8

emulation:
  T_vs_s: 0.2            # visual-servo period (3.3.1)
  inner_steps: 30        # model + jog updates per period (3.3.1)
  inner_step: divide     # 30 steps of T_vs/30; "fixed" uses inner_step_s (30 x 6.5 ms = 195 ms)
  inner_step_s: 0.0065   # T_robot of the real-time target board
  K_ix: 1                # 1/s, integration coefficients of 3.3.2
  K_iy: 10
  start_m: [1.925, 1.385, 0.150]   # middle of the X and Y strokes, Z half way
  jitter:
    enabled: false       # R2.4: the chapter 7 runs had T_vs 213 ms +- 115 ms
    mean_s: 0.213
    sd_s: 0.115
