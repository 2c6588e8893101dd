# The reference three-loop PID of the study (docs/guidance.md; config/FORMATS.md).
# Each loop: out = kp*e + ki*I + kd*e', I the running sum of e over steps
# (no dt, as in the original) clamped to +-integral_limit (the anti-windup).
integral_limit: 3.0
main_engine:          # e = target_dy - dy + x_coupling*dx; e' = -vy + x_coupling*vx
  kp: 10.0            # fe = out * (x_gain*|dx| + 1)
  ki: 0.0
  kd: 10.0
  target_dy: -0.1
  x_coupling: 0.1
  x_gain: 50.0
side_thrusters:       # e = -theta + x_coupling*dx; e' = -omega + x_coupling*vx; fs = -out
  kp: 5.0
  ki: 0.0
  kd: 6.0
  x_coupling: 0.2
nozzle:               # e = theta (- x_coupling*dx when |dx| > dx_min and dy < dy_max)
  kp: 0.085           # e' = omega (- x_coupling*vx, same condition); psi = out
  ki: 0.001
  kd: 10.55
  x_coupling: 0.06
  dx_min: 0.01
  dy_max: 0.5
