# hydestoc's ControlAck (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
uint64 request
bool accepted
string<=128 message
