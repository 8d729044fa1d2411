name: ch6-overpowered
description: "A current of (-1.3, 0, 0) m/s, beyond the thrusters' capacity (A15): must not be held"
current: [-1.3, 0.0, 0.0]
