# Scenario sets: named, seeded families of episodes (config/FORMATS.md).
# An episode's draw depends only on (set, base seed, episode index).
episode:
  timeout_s: 60.0
  rest:                  # at rest: both feet down and these held for hold_s
    speed_mps: 0.1
    omega_dps: 2.0
    hold_s: 0.5
  fitness:               # the five binary terms of the potential-based fitness
    miss_m: 1.0          # 1) at rest on the pad, 2) |miss| <= miss_m,
    td_vy_mps: 2.0       # 3) |td_vy| <= td_vy_mps, 4) |td_vx| <= td_vx_mps,
    td_vx_mps: 1.0       # 5) |tilt at touchdown| <= td_tilt_deg
    td_tilt_deg: 10.0

winds:                   # each a sum of named parts
  none: {}
  gusts:                 # the original's random one-step gusts while airborne
    gusts: {model: gusts, probability: 0.005, horizontal_n: 2000.0, downward_n: 2000.0}
  eps50:                 # the HYDESTOC work's 50 N epsilon-greedy wind alone (+-x, airborne)
    wind: {model: epsilon_greedy, force_n: 50.0, epsilon: 0.05, magnitude_scale: [0.8, 1.2]}
  gusts_eps50:           # every disturbance blows only while airborne (the original's)
    gusts: {model: gusts, probability: 0.005, horizontal_n: 2000.0, downward_n: 2000.0}
    wind: {model: epsilon_greedy, force_n: 50.0, epsilon: 0.05, magnitude_scale: [0.8, 1.2]}
  gusts_eps50_dir:       # the study's wind: its direction re-drawn over [0, 2 pi) in x-y
    gusts: {model: gusts, probability: 0.005, horizontal_n: 2000.0, downward_n: 2000.0}
    wind: {model: epsilon_greedy, force_n: 50.0, epsilon: 0.05, magnitude_scale: [0.8, 1.2],
           direction: random}
  gusts_eps50_ground:    # a stress test of the legs: the wind goes on after touchdown
    gusts: {model: gusts, probability: 0.005, horizontal_n: 2000.0, downward_n: 2000.0}
    wind: {model: epsilon_greedy, force_n: 50.0, epsilon: 0.05, magnitude_scale: [0.8, 1.2],
           on_ground: true}

sensors:
  perfect:
    sigma: {x_m: 0.0, y_m: 0.0, vx_mps: 0.0, vy_mps: 0.0, theta_deg: 0.0, omega_dps: 0.0}
    bias: {x_m: 0.0, y_m: 0.0, vx_mps: 0.0, vy_mps: 0.0, theta_deg: 0.0, omega_dps: 0.0}
  reference:
    sigma: {x_m: 0.01, y_m: 0.01, vx_mps: 0.02, vy_mps: 0.02, theta_deg: 0.1, omega_dps: 0.2}
    bias: {x_m: 0.0, y_m: 0.0, vx_mps: 0.0, vy_mps: 0.0, theta_deg: 0.0, omega_dps: 0.0}

sets:
  calm:                  # at rest, feet 20 m above the target, nothing random
    start: {feet_height_m: 20.0, x_m: [0.0, 0.0], vx_mps: [0.0, 0.0], vy_mps: [0.0, 0.0],
            theta_deg: [0.0, 0.0], omega_dps: [0.0, 0.0]}
    initial_kick: {fx_n: [0.0, 0.0], fy_n: [0.0, 0.0]}
    actuator_noise: off
    wind: none
    sensor: perfect
  reference:             # the original's start: small x offset, one random kick
    start: {feet_height_m: 20.0, x_m: [-0.1, 0.1], vx_mps: [0.0, 0.0], vy_mps: [0.0, 0.0],
            theta_deg: [0.0, 0.0], omega_dps: [0.0, 0.0]}
    initial_kick: {fx_n: [-6000.0, 6000.0], fy_n: [-26000.0, -20000.0]}
    actuator_noise: reference
    wind: gusts
    sensor: reference
  hard_starts:           # training (ddpg-hard-starts.json): the reference start, kicks to 15.3 m/s down
    start: {feet_height_m: 20.0, x_m: [-0.1, 0.1], vx_mps: [0.0, 0.0], vy_mps: [0.0, 0.0],
            theta_deg: [0.0, 0.0], omega_dps: [0.0, 0.0]}
    initial_kick: {fx_n: [-6000.0, 6000.0], fy_n: [-28000.0, -20000.0]}
    actuator_noise: reference
    wind: gusts
    sensor: reference
  dispersed:             # wider starts, all within what full thrust can stop from 20 m
    start: {feet_height_m: 20.0, x_m: [-3.0, 3.0], vx_mps: [-2.0, 2.0], vy_mps: [-12.0, -5.0],
            theta_deg: [-5.0, 5.0], omega_dps: [0.0, 0.0]}
    initial_kick: {fx_n: [0.0, 0.0], fy_n: [0.0, 0.0]}
    actuator_noise: reference
    wind: gusts
    sensor: reference
  wind50:                # the reference start plus the 50 N epsilon-greedy wind
    start: {feet_height_m: 20.0, x_m: [-0.1, 0.1], vx_mps: [0.0, 0.0], vy_mps: [0.0, 0.0],
            theta_deg: [0.0, 0.0], omega_dps: [0.0, 0.0]}
    initial_kick: {fx_n: [-6000.0, 6000.0], fy_n: [-26000.0, -20000.0]}
    actuator_noise: reference
    wind: gusts_eps50
    sensor: reference
  wind50_dir:      # the same with the study's random-direction wind
    start: {feet_height_m: 20.0, x_m: [-0.1, 0.1], vx_mps: [0.0, 0.0], vy_mps: [0.0, 0.0],
            theta_deg: [0.0, 0.0], omega_dps: [0.0, 0.0]}
    initial_kick: {fx_n: [-6000.0, 6000.0], fy_n: [-26000.0, -20000.0]}
    actuator_noise: reference
    wind: gusts_eps50_dir
    sensor: reference
  wind50_ground:   # the same with the wind blowing on the ground too
    start: {feet_height_m: 20.0, x_m: [-0.1, 0.1], vx_mps: [0.0, 0.0], vy_mps: [0.0, 0.0],
            theta_deg: [0.0, 0.0], omega_dps: [0.0, 0.0]}
    initial_kick: {fx_n: [-6000.0, 6000.0], fy_n: [-26000.0, -20000.0]}
    actuator_noise: reference
    wind: gusts_eps50_ground
    sensor: reference
