# hydestoc's Control (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
uint64 request
ArbiterChange change
int64 at_step  # -1: at the next step boundary
int64 from_episode  # -1: this episode on
bool every_episode  # with at_step: at that step of every episode
