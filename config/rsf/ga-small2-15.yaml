# The best individual of the GA run in docs/results/ga-small.md (`hydestoc-ga
# --preset small --seed 1`, runs/ga-small2, individual #15 of generation 1):
# the reference reward without the right-leg term and both action costs.
# Format: config/FORMATS.md ("Reward-shaping individual").
name: ga-small2-15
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
  leg_right: 0.0
  main_engine: 0.0
  side_engines: 0.0
  nozzle: 0.0
forms:
  x: square
  y: square
  vx: square
  vy: square
  theta: abs
  omega: abs
