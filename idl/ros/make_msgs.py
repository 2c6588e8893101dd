#!/usr/bin/env python3
"""Writes the ROS 2 interface package of the rig's types (hydestoc/msg/*.msg)
from idl/lander.idl, so that `ros2 topic echo` reads a rig run under
HYDESTOC_ROS_NAMES=1. ROS messages have no keys: a keyed IDL struct and its
message serialize alike, and rmw's type for hydestoc/msg/VehicleState is the
keyless hydestoc::msg::dds_::VehicleState_ the rig then uses.

    idl/ros/make_msgs.py IDL OUT_DIR     (the shipped ones: idl/ros/hydestoc/msg)
"""
import re
import sys
from pathlib import Path

PRIMITIVES = {"boolean": "bool", "uint8": "uint8", "int32": "int32", "uint32": "uint32",
              "int64": "int64", "uint64": "uint64", "double": "float64"}
FIELD = re.compile(r"^\s*(?:@key\s+)?(\w+)(?:<(\d+)>)?\s+(\w+)(?:\[(\w+)\])?;\s*(?://\s*(.*))?$")


def msg_type(idl_type, bound, structs):
    if idl_type == "string":
        return f"string<={bound}"
    if idl_type in PRIMITIVES:
        return PRIMITIVES[idl_type]
    if idl_type in structs:
        return idl_type
    sys.exit(f"{idl_type}: no ROS type for this IDL type")


def main(idl_file, out_dir):
    text = Path(idl_file).read_text()
    structs = re.findall(r"^struct (\w+) \{", text, re.M)
    # An array's size may be a constant of the IDL (const long kMaxSources = 4;).
    consts = dict(re.findall(r"^const long (\w+) = (\d+);", text, re.M))
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for name, body in re.findall(r"^struct (\w+) \{\n(.*?)^\};", text, re.M | re.S):
        lines = [f"# hydestoc's {name} (idl/lander.idl; made by idl/ros/make_msgs.py)."]
        for line in body.splitlines():
            if not line.strip() or line.strip().startswith("//"):
                continue
            m = FIELD.match(line)
            if not m:
                sys.exit(f"{idl_file}: struct {name}: cannot read '{line.strip()}'")
            idl_type, bound, field, count, comment = m.groups()
            if count and not count.isdigit():
                if count not in consts:
                    sys.exit(f"{idl_file}: struct {name}: {field}: no constant '{count}'")
                count = consts[count]
            t = msg_type(idl_type, bound, structs) + (f"[{count}]" if count else "")
            lines.append(f"{t} {field}" + (f"  # {comment}" if comment else ""))
        (out / f"{name}.msg").write_text("\n".join(lines) + "\n")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
