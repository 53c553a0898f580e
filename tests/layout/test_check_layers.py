#!/usr/bin/env python3
"""tools/check_layers.py on a small made-up tree: a private header (src/<layer>/x.hpp, included
as "<layer>/x.hpp") is refused from another layer, even one above it, and allowed from its own;
the layer's public header (bubbledem/<layer>/...) is allowed from above.

  tests/layout/test_check_layers.py CHECK_LAYERS_PY      exit 0 when the checker behaves
"""
import os
import subprocess
import sys
import tempfile

FILES = {
    "src/physics/step_control.hpp": "#pragma once\n",
    "src/physics/step.cpp": '#include "physics/step_control.hpp"\n',        # its own layer
    "include/bubbledem/physics/step.hpp": "#pragma once\n",
    "src/run/swarm.cpp": '#include "bubbledem/physics/step.hpp"\n',          # public: allowed
}
LEAK = ("src/run/leak.cpp", '#include "physics/step_control.hpp"\n')


def check(checker, root):
    r = subprocess.run([sys.executable, checker, root], capture_output=True, text=True)
    return r.returncode, r.stdout


def write(root, files):
    for rel, text in files.items():
        path = os.path.join(root, rel)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)


def main():
    checker = sys.argv[1]
    with tempfile.TemporaryDirectory() as root:
        write(root, FILES)
        rc, out = check(checker, root)
        if rc != 0:
            print(f"a clean tree was refused:\n{out}")
            return 1
        write(root, dict([LEAK]))
        rc, out = check(checker, root)
        want = 'src/run/leak.cpp (run) includes "physics/step_control.hpp", a private header of physics'
        if rc != 1 or want not in out or "1 problem(s)" not in out:
            print(f"the leak was not refused as expected (exit {rc}):\n{out}")
            return 1
    print("check_layers: a private header from another layer is refused")
    return 0


if __name__ == "__main__":
    sys.exit(main())
