#!/usr/bin/env python3
"""Writes docs/architecture.dot, the picture of the DDS rig, from the
repository itself: the processes from launch/sets.conf (every set's members,
the clock, the operator's hydestoc-ctl), what each may write from the DDS
Security permissions (launch/credentials.sh), what each reads from its code
(its Reader<...> types; sensor and wind through bus/state_node.h, every
guidance source through bus/guidance_node.h), and the topics' names from
components/bus/topic_traits.h. The lockstep's own topics (Hello, StepDone,
ExecutionTimes, Roster, EpisodeStart, Tick) link the clock to one box for
every member.

    docs/make_architecture.py            rewrite docs/architecture.dot (and,
                                         with Graphviz's dot, the .svg)
    docs/make_architecture.py --check    exit 1 if the .dot is not what the
                                         repository makes (the test suite)
"""
import re
import shutil
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DOT = ROOT / "docs" / "architecture.dot"
LOCKSTEP = {"hydestoc_hello", "hydestoc_step_done", "hydestoc_execution_times", "hydestoc_roster",
            "hydestoc_episode_start", "hydestoc_tick"}


def sets():
    members, sources = [], []
    for line in (ROOT / "launch" / "sets.conf").read_text().splitlines():
        words = line.split("#")[0].split()
        if not words:
            continue
        if words[0] == "source":
            sources.append(words[1])
        else:
            members += [m for m in words[1:] if m not in members]
    return members, sources


def topic_names():
    text = (ROOT / "components" / "bus" / "topic_traits.h").read_text()
    return dict(re.findall(r'^HYDESTOC_TOPIC(?:_OF_DEPTH)?\((\w+), "(\w+)"', text, re.M))


def writes(role, sources):
    text = (ROOT / "launch" / "credentials.sh").read_text()
    body = re.search(r"^publishes\(\) \{\n(.*?)^\}", text, re.M | re.S).group(1)
    member = re.search(r'^member="([^"]*)"', text, re.M).group(1).split()
    rules = dict(re.findall(r'^\s*(\S+)\) echo "([^"]*)"', body, re.M))
    fallback = re.search(r'^\s*\*\).*?\n\s*echo "([^"]*)"', body, re.M | re.S).group(1)
    line = rules.get(role, fallback if role in sources else "")
    return [t for t in line.replace("$member", " ".join(member)).split()]


def reads(role, sources, names):
    folder = ROOT / "components" / role
    code = "".join(p.read_text() for p in sorted(folder.glob("*.cpp")) + sorted(folder.glob("*.h")))
    types = set(re.findall(r"Reader<hydestoc_msg_(\w+)>", code))
    if "components/bus/state_node.h" in code:
        types.add("VehicleState")
    if role in sources:  # its node is bus/guidance_node.h's
        types.add("Measurement")
    return sorted(names[t] for t in types)


def dot():
    members, sources = sets()
    names = topic_names()
    processes = members + ["clock", "ctl"]
    out = ["// Made by docs/make_architecture.py from launch/sets.conf, launch/credentials.sh",
           "// and the members' code; docs/architecture.svg is drawn from it (dot -Tsvg).",
           "digraph hydestoc {",
           '  rankdir=LR; node [fontname="DejaVu Sans", fontsize=11]; edge [color="#555555"];',
           '  every [label="every member\\n(bus/lockstep_member)", shape=box, style="rounded,dashed"];']
    for p in processes:
        kind = "guidance source" if p in sources else "process"
        out.append(f'  "{p}" [label="hydestoc-{p}\\n({kind})", shape=box, style=rounded];')
    topics = sorted({t for p in processes for t in writes(p, sources)}
                    | {t for p in processes for t in reads(p, sources, names)})
    for t in topics:
        style = ', style=dashed' if t in LOCKSTEP else ""
        out.append(f'  "{t}" [label="{t.removeprefix("hydestoc_")}", shape=ellipse{style}];')
    for p in processes:
        for t in writes(p, sources):
            src = "every" if t in LOCKSTEP and p != "clock" else p
            line = f'  "{src}" -> "{t}";'
            if line not in out:
                out.append(line)
        for t in reads(p, sources, names):
            if t not in LOCKSTEP:
                out.append(f'  "{t}" -> "{p}";')
    for t in ("hydestoc_roster", "hydestoc_episode_start", "hydestoc_tick"):
        out.append(f'  "{t}" -> "every";')
    for t in ("hydestoc_hello", "hydestoc_step_done", "hydestoc_execution_times"):
        out.append(f'  "{t}" -> "clock";')
    out.append("}")
    return "\n".join(out) + "\n"


def main(argv):
    text = dot()
    if argv[1:] == ["--check"]:
        if not DOT.is_file() or DOT.read_text() != text:
            print(f"{DOT.relative_to(ROOT)} is not what the repository makes: run "
                  "docs/make_architecture.py (and commit the .dot and .svg)")
            return 1
        print("ok: docs/architecture.dot is the repository's")
        return 0
    if argv[1:]:
        sys.exit(__doc__)
    DOT.write_text(text)
    if shutil.which("dot"):
        subprocess.run(["dot", "-Tsvg", str(DOT), "-o", str(DOT.with_suffix(".svg"))], check=True)
    else:
        print("no dot (Debian's graphviz): docs/architecture.svg not redrawn", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
