# PID gains fitted by: hydestoc-pidfit --ensemble reference:16,dispersed:16 --seed 1 --jobs 2 --max-iterations 30 --step 0.1 --initial-radius 10 --evaluate 100 --out runs/pidfit-2
# Ceres cost 6077.73 -> 310.544
# Format: config/FORMATS.md ("PID gains").
integral_limit: 3
main_engine:
  kp: 13.983238833144133
  ki: -0.019731552329868927
  kd: 14.975211426759675
  x_coupling: 0.08739400015063259
  target_dy: -0.09490780142160317
  x_gain: 68.1571287912539
side_thrusters:
  kp: 11.552581463762774
  ki: -0.04189122771243333
  kd: 5.515531208790243
  x_coupling: 0.7872701637602444
nozzle:
  kp: 0.047378430817106576
  ki: -0.00028477984334861325
  kd: 6.088034530102609
  x_coupling: 0.03016161212260221
  dx_min: 0.01
  dy_max: 0.5
