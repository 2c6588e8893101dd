# The descent test law's settings (tests/laws/descent/descent.h).
speed_per_metre: 0.25
min_speed_mps: 0.4
throttle_hover: 0.15
throttle_gain: 0.4
tilt_gain: 1.0
tilt_rate_gain: 1.0
x_gain: 0.5
vx_gain: 1.5
