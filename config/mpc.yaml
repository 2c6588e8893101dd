# The MPC guidance (components/mpc/, config/FORMATS.md): each step it plans
# the rest of the descent with Ceres and flies the plan's first knot.
plan:
  knots: 10               # piecewise-constant controls over the horizon
  substeps_per_knot: 2    # midpoint steps of the planar model per knot
  horizon_min_s: 0.1      # the horizon is free (the plan picks its touchdown time) ...
  horizon_max_s: 6.0      # ... within these bounds
  throttle_max: 0.6       # of p (the engine's top)
  throttle_comfort: 0.5   # above it the plan pays weights.margin: headroom for gusts
  nozzle_max_deg: 12.0    # of the gimbal's 15
  touchdown_vy_mps: -0.25 # the planned vertical speed as the feet reach the pad
  glide_slope: 0.5        # the glide cone: |x| <= glide_offset_m + glide_slope * feet height
  glide_offset_m: 0.15
  descent_slope_per_s: 1.0   # the descent envelope: sink rate <= descent_offset_mps + slope * feet height
  descent_offset_mps: 0.3
weights:                  # residual = weight * error (least squares)
  x: 10.0                 # at touchdown: m
  vx: 20.0                # m/s
  y: 10.0                 # the feet's height, m
  vy: 6.0                 # m/s
  theta: 80.0             # rad: a plan that cannot stop in time brakes upright rather than tilt over
  omega: 5.0              # rad/s
  fuel: 1.0               # on the planned propellant, kg (residual: its square root)
  smooth: 0.05            # on each normalised control's change per knot
  path_theta: 5.0         # on the tilt at each knot, rad
  ground: 50.0            # on a foot below the pad before touchdown, m
  margin: 2.5             # on the throttle p above plan.throttle_comfort
  glide: 10.0             # on the pose outside the glide cone, m
  descent: 10.0           # on a sink rate above the descent envelope, m/s
  horizon_jump: 1.0       # on the horizon's change from the last plan's, s
solver:
  max_iterations_cold: 50 # the first plan of an episode
  max_iterations_warm: 15 # each later one, warm-started: the budget (no clock time)
validity:                 # a plan that ends farther off is no plan: the arbiter falls back
  max_miss_m: 1.0
  max_speed_error_mps: 1.0
robustness:               # the descent envelope guards against what the plan cannot foresee:
  envelope_full_at_mps2: 1.0  # its weight grows with the measured unexplained vertical acceleration (rms), full from this (0: always full)
  disturbance_memory_s: 1.0   # how long a disturbance is remembered
