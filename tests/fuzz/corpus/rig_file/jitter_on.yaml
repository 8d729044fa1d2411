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
  T_vs_s: 0.2
  inner_steps: 30
  inner_step: divide
  inner_step_s: 0.0065
  K_ix: 1
  K_iy: 10
  start_m: [1.925, 1.385, 0.150]
  jitter:
    enabled: true
    mean_s: 0.213
    sd_s: 0.115
