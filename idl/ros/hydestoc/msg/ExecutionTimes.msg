# hydestoc's ExecutionTimes (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
uint32 campaign  # one run of a clock
uint32 episode
string<=32 member
string<=16 role  # dynamics, sensor, wind, guidance, arbiter
string<=24 source  # guidance only: the source it serves
uint32 count  # the steps in exec_ns (at most kMaxExecTimes)
int64 first_step
uint32[64] exec_ns  # saturated at 2^32 - 1
