# hydestoc's Roster (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
uint32 campaign  # the clock run it belongs to
uint64 clock_started_us  # system clock; of two clocks on a rig the earlier keeps it
uint32 version
uint32 count
string<=32[16] members
string<=16[16] roles  # members[i]'s role
string<=32[16] participants  # members[i]'s participant GUID, 32 hex digits
