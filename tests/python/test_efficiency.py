"""bubbledem.efficiency() equals `bubbledem efficiency`'s efficiency.json, reports each
trajectory to progress, stops on an exception of it, and raises the command line's message
for bad input."""
import os
import unittest

import bubbledem
from cli import check_progress_stops, cli_error, read_json, run_cli, scratch

# Interception of a 20 um neutrally buoyant particle in potential flow (the cheapest case).
SETTINGS = {"flow.model": "potential", "bubble.rise_velocity_mm_s": 1, "numerics.max_dt_s": 5e-3,
            "particle.diameter_um": 20, "particle.density_kg_m3": 1000, "liquid.gravity_m_s2": 0,
            "forces.lubrication": False, "forces.van_der_waals": False, "forces.double_layer": False,
            "forces.hydrophobic": False, "film.critical_thickness_nm": 1,
            "numerics.path_fraction": 0.05, "efficiency.samples": 2, "efficiency.tolerance": 0.01}


def set_args(settings):
    args = []
    for k, v in settings.items():
        text = ("true" if v else "false") if isinstance(v, bool) else f'"{v}"' if isinstance(v, str) else repr(v)
        args += ["--set", f"{k}={text}"]
    return args


class EfficiencyEqualsCli(unittest.TestCase):
    def test_the_dict_is_efficiency_json(self):
        out = os.path.join(scratch(self), "cli")
        code, _, err = run_cli("efficiency", *set_args(SETTINGS), "--out", out)
        self.assertEqual(code, 0, err)
        calls = []
        mine = bubbledem.efficiency(settings=SETTINGS, progress=lambda *a: calls.append(a))
        self.assertEqual(mine, read_json(os.path.join(out, "efficiency.json")))
        a = 0.02  # R / R_b: interception in potential flow, E_c = (1 + a)^2 - 1 / (1 + a)
        self.assertAlmostEqual(mine["collision_efficiency"], (1 + a) ** 2 - 1 / (1 + a), delta=0.03 * 3 * a)
        self.assertIsNone(mine["correlations"]["gse"])
        phases = [c[0] for c in calls]
        self.assertEqual(set(phases), {"grazing", "attachment"})
        self.assertEqual([c[1] for c in calls if c[0] == "attachment"], [0, 1])
        self.assertTrue(all(c[2] == 0 for c in calls if c[0] == "grazing"))
        self.assertEqual(len(calls), mine["trajectories"])

    def test_an_exception_of_progress_stops_the_search_and_is_raised(self):
        check_progress_stops(self, lambda progress: bubbledem.efficiency(settings=SETTINGS, progress=progress), 2)

    def test_bad_input_raises_the_command_lines_message(self):
        for settings in [{"efficiency.samples": 0}, {"flow.model": "turbulent"}]:
            with self.subTest(settings=settings):
                out = os.path.join(scratch(self), "out")
                expected = cli_error("efficiency", *set_args(settings), "--out", out)
                with self.assertRaises(ValueError) as e:
                    bubbledem.efficiency(settings=settings)
                self.assertEqual(str(e.exception), expected)


if __name__ == "__main__":
    unittest.main()
