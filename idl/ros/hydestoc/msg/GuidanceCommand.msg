# hydestoc's GuidanceCommand (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
uint32 campaign  # one run of a clock
uint32 episode
int64 step
string<=24 source
string<=32 member
bool valid  # false: no command this step (the arbiter falls back)
float64 fe
float64 fs
float64 psi_rad
