# The reference vehicle and scene of the study (docs/vehicle-model.md), SI units.
# Body-frame points: origin at the body's bottom centre (the gimbal), y along
# the axis, x to the right. Every key is required; unknown keys are refused.
# The format is documented in config/FORMATS.md.
gravity_mps2: 9.81
step_s: 0.016666666666666666   # one control step, 1/60 s

body:
  width_m: 0.667
  length_m: 7.567
  mass_full_kg: 25.222          # includes the propellant
  inertia_com_full_kgm2: 121.27 # about the body's own centre of mass
  com_height_m: 3.783
propellant_kg: 5.044            # spread like the body: burning scales its mass and inertia

nozzle:
  mass_kg: 1.58
  com_below_gimbal_m: 0.2
  exit_below_gimbal_m: 0.40
  max_angle_deg: 15.0           # relative to the body axis
  rate_limit_dps: 0.0           # 0: follows the command at once (the reference)

legs:                           # rigid uniform struts; the left leg mirrors the right
  mass_kg: 1.89
  hinge_m: [0.333, 0.892]
  foot_m: [1.43, -0.65]

main_engine:                    # fe > 0: throttle p = offset + gain*fe; thrust = p*thrust_per_throttle
  throttle_offset: 0.3
  throttle_gain: 0.3
  thrust_per_throttle_n: 864.8
  flow_kgps_per_throttle: 0.9

side_thrusters:                 # |fs| <= dead_band is off; power s = clamp(|fs|, dead_band, 1)
  dead_band: 0.5
  force_per_power_n: 43.24
  height_m: 7.4
  flow_kgps_per_power: 0.018

actuator_noise:                 # the reference profile; scenarios turn it on or off
  main_scale: [0.5, 1.5]
  main_lateral: [-0.25, 0.25]
  side_scale: [0.7, 1.3]

zero_commands_after_touchdown: true

scene:
  pad_half_length_m: 4.95       # outside it is sea at the same height
  bound_x_m: 16.5
  bound_top_m: 22.0             # body bottom above this is out of bounds
  tilt_limit_deg: 35.0
  max_touchdown_vy_mps: 5.0     # a faster touchdown breaks the legs: a crash

contact:                        # each foot against the surface, through its leg's shock absorber
  stiffness_n_per_m1_5: 1.0e4   # Hunt-Crossley: ~6 cm static stroke per leg at full tank
  dissipation_s_per_m: 8.0      # restitution e ~ 1 - (2/3)(8 s/m) v: no rebound above 0.19 m/s
  friction: 0.8
  slip_speed_mps: 0.05

integrator:                     # see config/FORMATS.md for the measurements behind this
  method: runge_kutta_2         # runge_kutta_2 | runge_kutta_3 (fixed steps) | runge_kutta_merson
  accuracy: 1.0e-6              # runge_kutta_merson only
  substeps_in_flight: 1         # fixed-step methods: steps per control step in free flight
  substeps_near_ground: 4       # ... and while a foot is near or on the surface
  near_ground_m: 0.1
