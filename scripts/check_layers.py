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

# Each folder with the folders it may include from (besides itself).
ENV_CHAIN = ["common", "scenarios", "testbed/hazard", "testbed/core"]
ENVS = ENV_CHAIN + ["testbed/car", "testbed/mujoco"]
AGENTS = ["common", "agents/nn", "agents"]
ALLOWED = {
    "common": [],
    "scenarios": ["common"],
    "testbed/hazard": ["common", "scenarios"],
    "testbed/core": ["common", "scenarios", "testbed/hazard"],
    "testbed/car": ENV_CHAIN,
    "testbed/mujoco": ENV_CHAIN,
    "testbed": ENVS,
    "testbed/planning": ENV_CHAIN + ["testbed/car"],
    "agents/nn": ["common"],
    "agents": ["common", "agents/nn"],
    "metrics": ENVS + ["testbed", "testbed/planning"],
    "train/config": AGENTS,
    "train": ENVS + ["testbed", "testbed/planning", "metrics", "train/config"] + AGENTS,
    "cli": ENVS + ["testbed", "testbed/planning", "metrics", "train/config", "train"] + AGENTS,
}
# Folders on top of everything: they may include any project header.
TOP = ("tests", "bench", "fuzz", "python")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"')


def folder_of(path):
    """The layer of a repository path: the folder it sits in, if that folder is a layer."""
    folder = os.path.dirname(path)
    return folder if folder in ALLOWED else None


def main(root):
    bad = []
    for dirpath, dirnames, filenames in os.walk(root):
        rel_dir = os.path.relpath(dirpath, root)
        if rel_dir == ".":
            dirnames[:] = [d for d in dirnames if not d.startswith((".", "build"))]
            continue
        if rel_dir.split(os.sep)[0] in TOP:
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
