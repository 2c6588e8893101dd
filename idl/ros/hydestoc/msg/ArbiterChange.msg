# hydestoc's ArbiterChange (idl/lander.idl; made by idl/ros/make_msgs.py).
string<=32 rule  # the guidance rule's name (guidance_rule.h); empty: unchanged
bool set_h_switch
float64 h_switch_m
bool set_tvc
bool tvc
