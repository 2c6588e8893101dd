# The original reward of the rocket-lander environment (docs/learning.md,
# "Reward shaping"): every weight 1 but the nozzle cost, which it lacks.
# Format: config/FORMATS.md ("Reward-shaping individual").
name: reference
weights:
  pos: 1.0
  x: 1.0
  y: 1.0
  vel: 1.0
  vx: 1.0
  vy: 1.0
  theta: 1.0
  omega: 1.0
  leg_left: 1.0
  leg_right: 1.0
  main_engine: 1.0
  side_engines: 1.0
  nozzle: 0.0
forms:
  x: square
  y: square
  vx: square
  vy: square
  theta: abs
  omega: abs
