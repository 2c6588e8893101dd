# hydestoc's Tick (idl/lander.idl; made by idl/ros/make_msgs.py).
uint32 rig
uint32 campaign  # one run of a clock
uint32 episode
int64 step
uint32 more_steps  # also a go for steps k+1 .. k+more_steps (at most kMaxMoreSteps)
uint32 attempt
uint32 source_count  # the guidance sources on the roster now ...
string<=24[4] sources
string<=32[4] source_members  # ... and the member serving each
bool wind_active  # false: the wind member was dropped, no wind
bool has_change  # a live change the arbiter applies before step k
ArbiterChange change
bool roll_call  # every member reports StepDone(k), not only the dynamics
int64 hold_at_us  # hold: CLOCK_MONOTONIC (us) when the arbiter flies without late guidance; 0: wait
