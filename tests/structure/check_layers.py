#!/usr/bin/env python3
"""The layer order of hydestoc's sources (docs/architecture.md, "Layers"):
every #include "..." of a project header must point to a lower layer or to
the including file's own folder. Folders of one layer are peers and include
none of each other (a law includes no other law), and only the middleware
and above see the generated wire types (lander.h). The CMake link graph
goes down too: no target_link_libraries() in the CMakeLists.txt of
components/, sim/ and tuning/ links a library of a higher layer than the
linking target's. Prints each include and link that goes up (an include
also sideways), as FILE:LINE (a link's: the line naming the library), and
exits 1; exits 0 when there is none.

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
# The link graph: the folders whose CMakeLists.txt are read, the commands
# that make a target of source files, and what names a source file.
LINKED = ("sim", "components", "tuning")
DEFINES = ("add_library", "add_executable", "pybind11_add_module", "target_sources")
SOURCE_FILE = re.compile(r"\.(cpp|cc|c|h)$")
LINK_KEYWORDS = {"PUBLIC", "PRIVATE", "INTERFACE"}
BLOCK_ENDS = {"foreach": "endforeach", "function": "endfunction", "macro": "endmacro"}
CMAKE_TOKEN = re.compile(r'#[^\n]*|"(?:\\.|[^"\\])*"|[()]|[^\s()#"]+')
VARIABLE = re.compile(r"\$\{(\w+)\}")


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


def cmake_commands(text):
    """A CMake file's commands in order, each (name, [(argument, line)]):
    comments dropped, a quoted argument kept whole with its quotes."""
    commands, name, args, depth, word = [], None, [], 0, None
    for m in CMAKE_TOKEN.finditer(text):
        token = m.group()
        if token.startswith("#"):
            continue
        if depth == 0:
            if token == "(" and word:
                name, args, depth = word.lower(), [], 1
            word = token if token not in ("(", ")") else None
            continue
        if token in ("(", ")"):
            depth += 1 if token == "(" else -1
            if depth == 0:
                commands.append((name, args))
            continue
        args.append((token, text.count("\n", 0, m.start()) + 1))
    return commands


def block_end(commands, start):
    """The index of the command closing the block that commands[start] opens."""
    opening = commands[start][0]
    depth = 0
    for i in range(start, len(commands)):
        if commands[i][0] == opening:
            depth += 1
        elif commands[i][0] == BLOCK_ENDS[opening]:
            depth -= 1
            if depth == 0:
                return i
    raise ValueError(f"{opening}() without its {BLOCK_ENDS[opening]}()")


def expanded(args, variables):
    """The arguments with ${VAR} of `variables` replaced (others kept as
    written), an unquoted one split into the list it becomes."""
    out = []
    for arg, line in args:
        text = VARIABLE.sub(lambda m: variables.get(m.group(1), m.group(0)), arg)
        if text.startswith('"'):
            out.append((text.strip('"'), line))
        else:
            out += [(item, line) for item in re.split(r"[;\s]+", text) if item]
    return out


def unrolled(commands, variables):
    """The commands as CMake runs them, near enough for targets and links:
    set() variables expanded, foreach() loops unrolled, both branches of an
    if() kept, and the bodies of function() and macro() left out (the
    targets they make are named by their callers: not checked)."""
    out, i = [], 0
    while i < len(commands):
        name, args = commands[i]
        if name in BLOCK_ENDS:
            end = block_end(commands, i)
            if name == "foreach":
                (var, _), *items = expanded(args, variables)
                for item, _ in items:
                    out += unrolled(commands[i + 1:end], {**variables, var: item})
            i = end + 1
            continue
        args = expanded(args, variables)
        if name == "set" and args:
            variables[args[0][0]] = ";".join(a for a, _ in args[1:] if a != "PARENT_SCOPE")
        out.append((name, args))
        i += 1
    return out


def link_graph(root):
    """The targets of components/, sim/ and tuning/, each with the layer
    indices of its source files (of those in a layer folder), and every
    link: (CMakeLists.txt, line, target, library)."""
    layers_of, links = {}, []
    for top in LINKED:
        for f in sorted((root / top).rglob("CMakeLists.txt")):
            rel = f.relative_to(root).as_posix()
            folder = f.parent.relative_to(root)
            try:
                commands = unrolled(cmake_commands(f.read_text()), {})
            except ValueError as e:
                sys.exit(f"{rel}: {e}")
            for name, args in commands:
                if not args or "${" in args[0][0]:
                    continue
                target = args[0][0]
                if name in DEFINES:
                    for source, _ in args[1:]:
                        place = folder_of((folder / source).as_posix())
                        if SOURCE_FILE.search(source) and place:
                            layers_of.setdefault(target, set()).add(layer_index(place))
                elif name == "target_link_libraries":
                    links += [(rel, line, target, library) for library, line in args[1:]
                              if library not in LINK_KEYWORDS]
    return layers_of, links


def link_violations(root):
    """Each link up, and how many links were checked: a link goes up when
    the linked library's lowest source layer is above the linking target's
    highest (a library of several folders, such as hydestoc_components of
    the plant and the arbiter, may be linked from its lowest up). A link to
    or from a target none of whose sources is placed (another package's, or
    one of generated sources only, such as the source registry) is not
    checked."""
    layers_of, links = link_graph(root)
    checked = [link for link in links if link[2] in layers_of and link[3] in layers_of]
    found = []
    for rel, line, target, library in checked:
        mine, theirs = max(layers_of[target]), min(layers_of[library])
        if theirs > mine:
            found.append(f"{rel}:{line}: {target} ({LAYERS[mine][0]}) links {library} "
                         f"({LAYERS[theirs][0]}), a library of a higher layer")
    return found, len(checked)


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
    ups, links = link_violations(root)
    found += ups
    for v in found:
        print(v)
    for d in unplaced:
        print(f"{d}: a folder of no layer (tests/structure/check_layers.py, LAYERS)")
    sys.stdout.flush()
    if found or unplaced:
        print(f"{len(found) + len(unplaced)} layer violation(s)", file=sys.stderr)
        return 1
    print(f"ok: every include, and each of the {links} links between the project's targets, goes "
          f"down the {len(LAYERS)} layers")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
