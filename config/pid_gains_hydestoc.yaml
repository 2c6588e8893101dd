# PID gains for HYDESTOC: launch/fit_hydestoc_gains.sh, two stages; the second:
# PID gains fitted by: hydestoc-pidfit --controller hydestoc --policy config/policies/ddpg-reference.json --h-switch 8 --blend-steps 60 --side-modulation sigma-delta --jobs 2 --evaluate 200 --eval-sets reference --eval-seed 7001 --log-level warn --gains STAGE1 --ensemble reference:32,dispersed:32 --seed 2 --max-iterations 60 --scale miss=0.03 --scale td_vy=0.1 --scale fuel=4 --scale lateral_rms=1
# Ceres cost 1451.35 -> 786.892
# Format: config/FORMATS.md ("PID gains").
integral_limit: 3
main_engine:
  kp: 20.4467766324005
  ki: -0.032215800792937455
  kd: 19.663829389992507
  x_coupling: 0.0784938329804761
  target_dy: -0.05046754264448594
  x_gain: 54.37356174862515
side_thrusters:
  kp: 10.219253612259825
  ki: -0.0434100994862283
  kd: 3.366888968343229
  x_coupling: 2.957437614735646
nozzle:
  kp: 0.031682380851369873
  ki: -0.00044395215922473383
  kd: 15.0663894356701
  x_coupling: 0.01189307648870197
  dx_min: 0.01
  dy_max: 0.5
