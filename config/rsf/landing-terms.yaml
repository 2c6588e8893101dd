# The reference reward (reference.yaml) with the two optional landing terms
# (config/FORMATS.md): a rest on the pad earns 2 per fitness term met instead
# of a flat +10, and at the first foot contact the reward gives back the
# potential's credit for the legs' braking. With --action-repeat 4 --n-step 3
# --episodes 600 it is the trainer's reliable command (docs/learning.md, "Reliable training").
name: landing-terms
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
landing_bonus: fitness
touchdown_impact: 1
