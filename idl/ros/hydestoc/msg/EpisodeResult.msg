# hydestoc's EpisodeResult (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
uint32 campaign  # one run of a clock
uint32 episode
uint8 outcome  # the order of kAllOutcomes
string<=96 reason
int64 steps
float64 time_s
float64 miss_m
bool touched_down
float64 td_vx_mps
float64 td_vy_mps
float64 td_tilt_rad
float64 td_time_s
float64 max_tilt_rad
float64 fuel_kg
float64 fitness
int64 fallbacks
