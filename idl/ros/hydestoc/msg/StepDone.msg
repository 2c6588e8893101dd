# hydestoc's StepDone (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
uint32 campaign  # one run of a clock
uint32 episode
int64 step  # -1: reset for the episode done
uint32 attempt
string<=32 member
bool episode_over  # dynamics: the episode ended in this step
