#!/usr/bin/env python3
"""The layer check can fail: in small trees, an include that runs up a layer and a bench/ or python/ file
that includes a private header are reported; the public header and a header below pass."""
import importlib.util
import os
import sys
import tempfile

spec = importlib.util.spec_from_file_location("check_layers", sys.argv[1])
check_layers = importlib.util.module_from_spec(spec)
spec.loader.exec_module(check_layers)


def tree(files):
    root = tempfile.mkdtemp()
    for path, text in files.items():
        os.makedirs(os.path.join(root, os.path.dirname(path)), exist_ok=True)
        with open(os.path.join(root, path), "w", encoding="utf-8") as f:
            f.write(text)
    return root


def fails(files):
    return check_layers.main(tree(files)) == 1


base = {"agents/agent.h": "#pragma once\n", "common/rng.h": "#pragma once\n", "include/usc/agents.h": "#pragma once\n"}
ok = dict(base, **{"bench/b.cpp": '#include "usc/agents.h"\n', "agents/a.cpp": '#include "common/rng.h"\n'})
cases = [
    ("public header and a header below", ok, False),
    ("bench/ includes a private header", dict(ok, **{"bench/b.cpp": '#include "agents/agent.h"\n'}), True),
    ("python/ includes a private header", dict(ok, **{"python/src/p.cpp": '#include "common/rng.h"\n'}), True),
    ("an include up a layer", dict(ok, **{"common/c.cpp": '#include "agents/agent.h"\n'}), True),
]
bad = [name for name, files, want in cases if fails(files) != want]
for name in bad:
    print("check_layers_cases: wrong verdict:", name)
sys.exit(1 if bad else 0)
