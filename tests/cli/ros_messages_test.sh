#!/usr/bin/env bash
# The shipped ROS 2 messages (idl/ros/hydestoc/msg) are what
# idl/ros/make_msgs.py makes of idl/lander.idl: a changed IDL with stale
# messages fails here. And the generator refuses an IDL type it cannot map.
set -uo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
work=$(mktemp -d "${TMPDIR:-/tmp}/hydestoc-msgtest-XXXXXX")
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 "$root/idl/ros/make_msgs.py" "$root/idl/lander.idl" "$work/msg" ||
  { echo "FAIL: make_msgs.py exited $?"; exit 1; }
diff -r "$work/msg" "$root/idl/ros/hydestoc/msg" ||
  { echo "FAIL: idl/ros/hydestoc/msg is not what idl/lander.idl makes (run idl/ros/make_msgs.py)"; exit 1; }
[ "$(find "$work/msg" -name '*.msg' | wc -l)" -eq "$(grep -c '^struct ' "$root/idl/lander.idl")" ] ||
  { echo "FAIL: not one message per IDL struct"; exit 1; }
printf 'module m {\nstruct S {\n  float x;\n};\n};\n' > "$work/bad.idl"
out=$(/usr/bin/python3 "$root/idl/ros/make_msgs.py" "$work/bad.idl" "$work/bad" 2>&1) &&
  { echo "FAIL: an IDL float was taken"; exit 1; }
grep -q "float: no ROS type" <<< "$out" || { echo "FAIL: no reason given: $out"; exit 1; }
echo "ok: the ROS 2 messages are the IDL's"
