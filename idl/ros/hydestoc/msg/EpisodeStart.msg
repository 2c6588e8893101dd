# hydestoc's EpisodeStart (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
uint32 campaign  # one run of a clock
uint32 episode  # index in the campaign
uint64 base_seed
string<=32 scenario  # scenario set
string<=32 wind  # wind name (the set's own or an override)
string<=32 rule  # the guidance rule's name (guidance_rule.h)
float64 h_switch_m
bool tvc
bool latch
int32 blend_steps  # bumpless handover steps (0: none)
uint8 side_modulation  # 0 off, 1 sigma-delta
