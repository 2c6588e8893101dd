# hydestoc's WindForce (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
uint32 campaign  # one run of a clock
uint32 episode
int64 step
float64 fx_n
float64 fy_n
