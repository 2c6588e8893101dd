# The landing-terms reward (landing-terms.yaml) with the x-position term
# weighted 3 instead of 1: the potential credits a metre of miss three times
# as much. With --below-minimum pulses --side-modulation sigma-delta
# --action-repeat 4 --n-step 3 --episodes 600 it trained
# config/policies/ddpg-pulses.json (docs/results/ddpg-pulses.md).
name: landing-terms-x3
weights:
  pos: 1.0
  x: 3.0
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
landing_bonus: fitness
touchdown_impact: 1
