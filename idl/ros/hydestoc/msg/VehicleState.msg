# hydestoc's VehicleState (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
uint32 campaign  # one run of a clock
uint32 episode
int64 step
float64 t_s
float64 x_m
float64 y_m
float64 vx_mps
float64 vy_mps
float64 theta_rad
float64 omega_radps
float64 propellant_kg
float64 nozzle_rad
bool foot_contact_left
bool foot_contact_right
float64 foot_height_left_m
float64 foot_height_right_m
bool done  # the episode ended with this state
