control:
  Ts: 0.1
  Ts: 0.2
