# hydestoc's ActuatorCommand (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
uint32 campaign  # one run of a clock
uint32 episode
int64 step
string<=24 source  # the source selected
bool valid  # false: no usable source (a rig fault)
float64 fe
float64 fs  # what the thrusters fly (after modulation)
float64 psi_rad
float64 fs_commanded  # the selected side command before modulation
int64 fallbacks  # in this episode so far
uint32 held_count  # overrun policy hold: the sources whose command was late ...
string<=24[4] held  # ... flown without (their late command is dropped)
