# Only the tilt and the two engine costs on, like the study's winning
# individual #17 (method.md §2).
name: angle-and-thrust
weights:
  pos: 0.0
  x: 0.0
  y: 0.0
  vel: 0.0
  vx: 0.0
  vy: 0.0
  theta: 1.0
  omega: 0.0
  leg_left: 0.0
  leg_right: 0.0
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
