# PID gains for HYDESTOC: launch/fit_hydestoc_gains.sh, four stages; the last:
# PID gains fitted by: hydestoc-pidfit --controller hydestoc --policy config/policies/ddpg-reference.json --h-switch 8 --blend-steps 60 --side-modulation sigma-delta --jobs 2 --evaluate 200 --eval-seed 7001 --log-level warn --gains STAGE4-START --eval-sets reference,wind50 --ensemble reference:32,dispersed:16,wind50:16 --scale miss=0.01 --scale td_vy=0.2 --scale fuel=2 --scale lateral_rms=1 --bound side_thrusters.x_coupling=0:48 --bound side_thrusters.kp=0.5:90 --bound main_engine.target_dy=-0.3:0.05 --seed 4 --max-iterations 40
# Ceres cost 2494.74 -> 906.001
# Format: config/FORMATS.md ("PID gains").
integral_limit: 3
main_engine:
  kp: 23.68406909885976
  ki: -0.07910342917326102
  kd: 20.823457050588743
  x_coupling: 0.08246619669114513
  target_dy: 0.008391973856510027
  x_gain: 54.973017666564544
  descent_knee: 1.4262562321696453
side_thrusters:
  kp: 13.86928922363467
  ki: -0.02383320022761867
  kd: 1.8082539898336076
  x_coupling: 18.994467050425683
nozzle:
  kp: 0.03963492728177598
  ki: -0.001311197256174896
  kd: 17.85225410613931
  x_coupling: 0.007776159329077825
  dx_min: 0.01
  dy_max: 0.5
