"""`cmake --install` puts an importable module and its stubs under the prefix, and the stubs
(python/bubbledem.pyi) declare exactly the module's names with its parameters."""
import ast
import os
import re
import subprocess
import sys
import unittest

import bubbledem
from cli import SOURCE_DIR, scratch


def stub_functions(tree):
    """{name: [parameter, ...]} of the stub's functions, and Run's and Swarm's methods as Run.name."""
    out = {}
    for node in tree.body:
        if isinstance(node, ast.FunctionDef):
            out[node.name] = [a.arg for a in node.args.args + node.args.kwonlyargs]
        if isinstance(node, ast.ClassDef) and node.name in ("Run", "Swarm"):
            for f in node.body:
                if isinstance(f, ast.FunctionDef):
                    out[node.name + "." + f.name] = [a.arg for a in f.args.args + f.args.kwonlyargs]
    return out


def module_parameters(fn):
    """Parameter names from pybind11's signature line, e.g. 'simulate(experiment: object = None, *, ...)'."""
    head = fn.__doc__.splitlines()[0]
    inner = head[head.index("(") + 1:head.rindex(")")]
    return [p.split(":")[0].strip() for p in re.split(r",\s*(?![^\[]*\])", inner) if p.strip() not in ("*", "")]


class Stubs(unittest.TestCase):
    def test_the_stubs_declare_the_modules_functions(self):
        with open(os.path.join(SOURCE_DIR, "python", "bubbledem.pyi")) as f:
            stubs = stub_functions(ast.parse(f.read()))
        public = {n for n in dir(bubbledem) if not n.startswith("_") and n not in ("Run", "Swarm")}
        self.assertEqual({n for n in stubs if "." not in n}, public)
        for name in public:
            self.assertEqual(stubs[name], module_parameters(getattr(bubbledem, name)), name)
            self.assertGreater(len(getattr(bubbledem, name).__doc__.splitlines()[-1]), 50, name)
        for method in ("save", "to_pandas"):
            self.assertEqual(stubs["Run." + method], module_parameters(getattr(bubbledem.Run, method)))
        for prop in ("summary", "trajectory"):
            self.assertTrue(getattr(bubbledem.Run, prop).__doc__)
        self.assertEqual(stubs["Swarm.save"], module_parameters(bubbledem.Swarm.save))
        for prop in ("summary", "series", "particles"):
            self.assertTrue(getattr(bubbledem.Swarm, prop).__doc__)


class Install(unittest.TestCase):
    def test_cmake_install_gives_an_importable_module(self):
        prefix = scratch(self)
        subprocess.run([os.environ["CMAKE_COMMAND"], "--install", os.environ["BUBBLEDEM_BUILD_DIR"],
                        "--component", "python", "--prefix", prefix], check=True, capture_output=True)
        site = os.path.join(prefix, f"lib/python{sys.version_info.major}.{sys.version_info.minor}/dist-packages")
        self.assertIn("bubbledem.pyi", os.listdir(site))
        env = dict(os.environ, PYTHONPATH=site)
        p = subprocess.run([sys.executable, "-c", "import bubbledem; print(bubbledem.__file__); "
                            "print(bubbledem.simulate(x0_um=100, settings={'run.stop_at': 'D'}).summary['captured'])"],
                           env=env, capture_output=True, text=True, cwd=prefix)
        self.assertEqual(p.returncode, 0, p.stderr)
        path, captured = p.stdout.split()
        self.assertTrue(path.startswith(site), path)
        self.assertIn(captured, ("True", "False"))


if __name__ == "__main__":
    unittest.main()
