#!/usr/bin/env python3
"""Fails when a source file includes a project header from a folder above its own.

The folders are layers (docs/architecture.md). A file may include headers from its own folder
and from the folders below it, never from above and never from a sibling on the same level
(testbed/car and testbed/mujoco do not know each other). Run by ctest as the test `layers`;
prints one line per offending include: file:line: includes "header" (folder above).
"""
import os
import re
import sys

# The layers are CMake's link graph, written once in CMakeLists.txt: `usc_library(<name> <folder> DEPS ...)`
# gives each folder its library and the libraries it links, and `target_link_libraries(usc PRIVATE ...)` the
# program's (cli/). A folder may include from the folders of every library it links, directly or through others.
LIBRARY = re.compile(r"^\s*usc_library\(\s*(\w+)\s+(\S+)\s+DEPS([^)]*)\)", re.M)
PROGRAM = re.compile(r"^\s*target_link_libraries\(\s*usc\s+PRIVATE([^)]*)\)", re.M)


def layers_from_cmake(root):
    """{folder: [folders it may include from]} from the libraries' link graph."""
    with open(os.path.join(root, "CMakeLists.txt"), encoding="utf-8") as f:
        text = f.read()
    folder_of_lib, deps = {}, {}
    for name, folder, dep_text in LIBRARY.findall(text):
        folder_of_lib[name] = folder
        deps[name] = [d for d in dep_text.split() if d.startswith("usc_")]
    program = PROGRAM.search(text)
    folder_of_lib["usc"] = "cli"
    deps["usc"] = [d for d in program.group(1).split() if d.startswith("usc_")] if program else []

    def below(lib, seen):
        for d in deps.get(lib, []):
            if d not in seen and d in folder_of_lib:
                seen.add(d)
                below(d, seen)
        return seen

    return {folder_of_lib[lib]: sorted({folder_of_lib[d] for d in below(lib, set())}) for lib in folder_of_lib}


ALLOWED = layers_from_cmake(os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
# Folders on top of everything: they may include any project header.
TOP = ("tests", "bench", "fuzz", "python", "include")
# Of those, the public API's users (docs/architecture.md, "The public API"): their project headers are usc/*.h.
PUBLIC_ONLY = ("bench", "python")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def folder_of(path):
    """The layer of a repository path: the folder it sits in, if that folder is a layer."""
    folder = os.path.dirname(path)
    return folder if folder in ALLOWED else None


def private_includes(root, rel_dir, filenames):
    """Lines of a public-API user that include a project header other than include/usc/*.h."""
    out = []
    for name in filenames:
        if not name.endswith((".h", ".cpp")):
            continue
        rel = os.path.join(rel_dir, name).replace(os.sep, "/")
        with open(os.path.join(root, rel), encoding="utf-8") as f:
            for lineno, line in enumerate(f, 1):
                m = INCLUDE.match(line)
                if m and "/" in m.group(1) and not m.group(1).startswith("usc/"):
                    if os.path.exists(os.path.join(root, m.group(1))):
                        out.append(f'{rel}:{lineno}: includes "{m.group(1)}"; {rel_dir.split("/")[0]}/ includes only the public usc/*.h headers')
    return out


def main(root):
    bad = []
    for dirpath, dirnames, filenames in os.walk(root):
        rel_dir = os.path.relpath(dirpath, root)
        if rel_dir == ".":
            dirnames[:] = [d for d in dirnames if not d.startswith((".", "build"))]
            continue
        top = rel_dir.split(os.sep)[0]
        if top in PUBLIC_ONLY:
            bad.extend(private_includes(root, rel_dir, filenames))
            continue
        if top in TOP:
            continue
        for name in filenames:
            if not name.endswith((".h", ".cpp")):
                continue
            rel = os.path.join(rel_dir, name).replace(os.sep, "/")
            own = folder_of(rel)
            if own is None:
                bad.append(f"{rel}:1: file is in no layer (add its folder to scripts/check_layers.py)")
                continue
            with open(os.path.join(root, rel), encoding="utf-8") as f:
                for lineno, line in enumerate(f, 1):
                    m = INCLUDE.match(line)
                    if not m:
                        continue
                    header = m.group(1)
                    if "/" not in header:
                        continue  # a generated or local header next to the file
                    target = folder_of(header)
                    if target is None:
                        if os.path.exists(os.path.join(root, header)):
                            bad.append(f'{rel}:{lineno}: includes "{header}", a file in no layer')
                        continue
                    if target != own and target not in ALLOWED[own]:
                        bad.append(f'{rel}:{lineno}: includes "{header}" ({target}/ is not below {own}/)')
    for line in bad:
        print(line)
    if bad:
        print(f"check_layers: {len(bad)} include(s) run against the layers (docs/architecture.md)")
        return 1
    print("check_layers: every include runs down a layer")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..")))
