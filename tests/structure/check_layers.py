#!/usr/bin/env python3
"""The layer order of hydestoc's sources (docs/architecture.md, "Layers"):
every #include "..." of a project header must point to a lower layer or to
the including file's own folder. Folders of one layer are peers and include
none of each other (a law includes no other law), and only the middleware
and above see the generated wire types (lander.h). Prints each include that
goes up or sideways, as FILE:LINE, and exits 1; exits 0 when there is none.

    tests/structure/check_layers.py [ROOT]   (ROOT: the repository, default ..)
"""
import re
import sys
from pathlib import Path

# Lowest first; each entry: a layer's name and its folders.
LAYERS = [
    ("base", ["sim/base"]),
    ("sim", ["sim"]),
    ("guidance", ["components/guidance"]),
    ("bus", ["components/bus"]),
    # The plant's parts and the laws (the laws besides the PID: the build's
    # list, hydestoc_guidance_sources, read in main()).
    ("components", ["components/dynamics", "components/sensor", "components/wind",
                    "components/pid"]),
    ("arbiter", ["components/arbiter"]),
    ("rig", ["components/rig"]),
    ("campaign", ["components/campaign"]),
    ("tools", ["components/clock", "components/record", "components/ctl"]),
    # The offline tools' families; the GA and the Python module build on
    # the trainer.
    ("tuning", ["tuning/training", "tuning/pidfit", "tuning/study", "tuning/report"]),
    ("on training", ["tuning/ga", "tuning/python"]),
]
# Every folder directly under these belongs to a layer.
PLACED = ("components", "tuning")
# The generated wire types, first seen by the middleware.
WIRE_HEADERS = {"lander.h": "bus", "lander_ros.h": "bus"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
SOURCES = ("*.h", "*.cpp")


def folder_of(path):
    """The layer folder holding `path` (a repository-relative path), the
    longest that matches, or None."""
    best = None
    for _, folders in LAYERS:
        for folder in folders:
            if (path == folder or path.startswith(folder + "/")) and (
                    best is None or len(folder) > len(best)):
                best = folder
    return best


def layer_index(folder):
    for i, (_, folders) in enumerate(LAYERS):
        if folder in folders:
            return i
    raise KeyError(folder)


def violations(root):
    found = []
    for _, folders in LAYERS:
        for folder in folders:
            base = root / folder
            if not base.is_dir():
                continue
            for pattern in SOURCES:
                for f in sorted(base.rglob(pattern)):
                    rel = f.relative_to(root).as_posix()
                    own = folder_of(rel)
                    if own != folder:
                        continue  # a deeper layer folder's file: checked as its own
                    found += file_violations(root, f, rel, own)
    return found


def file_violations(root, f, rel, own):
    out = []
    mine = layer_index(own)
    for number, line in enumerate(f.read_text(errors="replace").splitlines(), 1):
        m = INCLUDE.match(line)
        if not m:
            continue
        target = m.group(1)
        if target in WIRE_HEADERS:
            lowest = next(i for i, (name, _) in enumerate(LAYERS) if name == WIRE_HEADERS[target])
            if mine < lowest:
                out.append(f"{rel}:{number}: includes {target}, the wire's types: only "
                           f"{WIRE_HEADERS[target]} and above may")
            continue
        theirs = folder_of(target)
        if theirs is None or theirs == own:
            continue
        if layer_index(theirs) > mine:
            out.append(f"{rel}:{number}: includes {target}: {theirs} "
                       f"({LAYERS[layer_index(theirs)][0]}) is above {own} ({LAYERS[mine][0]})")
        elif layer_index(theirs) == mine:
            out.append(f"{rel}:{number}: includes {target}: {theirs} is a peer of {own} "
                       f"(layer {LAYERS[mine][0]}: peers include none of each other)")
    return out


def guidance_laws(root):
    """The laws of the build's list (components/CMakeLists.txt), each a
    folder of components/."""
    text = (root / "components" / "CMakeLists.txt").read_text()
    m = re.search(r"^set\(hydestoc_guidance_sources ([^)$]*)\)", text, re.M)
    if not m:
        sys.exit(f"{root}/components/CMakeLists.txt: no set(hydestoc_guidance_sources ...)")
    return [f"components/{law}" for law in m.group(1).split()]


def main(argv):
    root = Path(argv[1] if len(argv) > 1 else Path(__file__).resolve().parents[2])
    if not (root / "components").is_dir():
        sys.exit(f"{root}: not a hydestoc repository (no components/)")
    next(folders for name, folders in LAYERS if name == "components").extend(guidance_laws(root))
    unplaced = sorted(d.relative_to(root).as_posix() for top in PLACED if (root / top).is_dir()
                      for d in (root / top).iterdir()
                      if d.is_dir() and folder_of(d.relative_to(root).as_posix()) is None)
    found = violations(root)
    for v in found:
        print(v)
    for d in unplaced:
        print(f"{d}: a folder of no layer (tests/structure/check_layers.py, LAYERS)")
    sys.stdout.flush()
    if found or unplaced:
        print(f"{len(found) + len(unplaced)} layer violation(s)", file=sys.stderr)
        return 1
    print(f"ok: every include goes down the {len(LAYERS)} layers")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
