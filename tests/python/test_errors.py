"""Bad inputs raise ValueError with the command line's message, and nothing is written."""
import math
import os
import unittest

import bubbledem
from cli import cli_error, run_cli, scratch

# (command-line arguments, the same as simulate() keywords)
SIMULATE = [
    (["--set", "film.modle=surface"], {"settings": {"film.modle": "surface"}}),
    (["--set", "particle.diameter_um=-5"], {"settings": {"particle.diameter_um": -5}}),
    (["--set", "particle.diameter_um=nan"], {"settings": {"particle.diameter_um": math.nan}}),
    (["--set", "film.model=3"], {"settings": {"film.model": 3}}),
    (["--set", "forces.drag=1"], {"settings": {"forces.drag": 1}}),
    (["--set", "release.orientation_quat=[0, 0, 0]"], {"settings": {"release.orientation_quat": [0, 0, 0]}}),
    (["--set", "numerics.min_dt_s=1e-3"], {"settings": {"numerics.min_dt_s": 1e-3}}),
    (["--theta-deg", "200"], {"theta_deg": 200}),
    (["--theta-deg", "40"], {"theta_deg": 40}),
    (["--posture", "12"], {"posture": 12}),
    (["--x0-um", "6000"], {"x0_um": 6000.0}),
    (["--shape", "nosuch"], {"shape": "nosuch"}),
    (["--shape", "/nonexistent/grain.stl"], {"shape": "/nonexistent/grain.stl"}),
]


class ErrorsAreTheCommandLines(unittest.TestCase):
    def test_simulate(self):
        for args, kwargs in SIMULATE:
            with self.subTest(args=args):
                out = os.path.join(scratch(self), "out")
                expected = cli_error("simulate", *args, "--out", out)
                with self.assertRaises(ValueError) as e:
                    bubbledem.simulate(**kwargs)
                self.assertEqual(str(e.exception), expected)
                self.assertFalse(os.path.exists(out))
                # config() checks as `config` does (which loads no mesh)
                code, _, err = run_cli("config", *args)
                if code == 0:
                    bubbledem.config(**kwargs)
                    continue
                with self.assertRaises(ValueError) as e:
                    bubbledem.config(**kwargs)
                self.assertEqual("bubbledem: error: " + str(e.exception) + "\n", err)

    def test_experiment_file(self):
        d = scratch(self)
        path = os.path.join(d, "bad.toml")
        with open(path, "w") as f:
            f.write("[particle]\ndiameter_um = 100\n\n[bubble]\nradius_um = \"big\"\n")
        expected = cli_error("simulate", path, "--out", os.path.join(d, "out"))
        self.assertIn("bad.toml:5", expected)
        with self.assertRaises(ValueError) as e:
            bubbledem.simulate(path)
        self.assertEqual(str(e.exception), expected)

    def test_critical_posture(self):
        for args, posture in [(["--posture", "12"], 12), (["--posture", "every"], "every")]:
            with self.subTest(posture=posture):
                expected = cli_error("critical", "--shape", "irregular-a", *args, "--out",
                                     os.path.join(scratch(self), "out"))
                with self.assertRaises(ValueError) as e:
                    bubbledem.critical(shape="irregular-a", posture=posture)
                self.assertEqual(str(e.exception), expected)

    def test_study_file(self):
        d = scratch(self)
        path = os.path.join(d, "study.toml")
        with open(path, "w") as f:
            f.write('[study]\nname = "bad"\nshapes = ["sphere", "nosuch"]\ntheta_deg = [55.4]\n')
        out = os.path.join(d, "out")
        expected = cli_error("study", path, "--out", out)
        with self.assertRaises(ValueError) as e:
            bubbledem.study(path, out)
        self.assertEqual(str(e.exception), expected)
        self.assertFalse(os.path.exists(out))

    def test_shape(self):
        expected = cli_error("shape", "/nonexistent/grain.stl", "--json")
        with self.assertRaises(ValueError) as e:
            bubbledem.shape("/nonexistent/grain.stl")
        self.assertEqual(str(e.exception), expected)

    def test_a_value_of_another_type_is_a_type_error(self):
        for bad in ({"particle.diameter_um": {"um": 100}}, {"release.orientation_quat": [1, None, 0, 0]}):
            with self.subTest(bad=bad):
                with self.assertRaises(TypeError) as e:
                    bubbledem.simulate(settings=bad)
                self.assertIn(next(iter(bad)), str(e.exception))
        with self.assertRaises(TypeError):
            bubbledem.simulate(theta_deg="55.4")


if __name__ == "__main__":
    unittest.main()
