# hydestoc's Hello (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
string<=32 member  # unique per process, e.g. "pid-12345"
string<=16 role  # dynamics, sensor, wind, guidance, arbiter
string<=24 source  # guidance only: the source name it serves
bool leaving  # true: a clean goodbye
uint64 config_digest  # of its vehicle, scenarios and gains files
string<=36 host  # the kernel's boot id: processes of one host share it
