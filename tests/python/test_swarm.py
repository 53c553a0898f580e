"""bubbledem.swarm() equals `bubbledem swarm` bit for bit: the summary, the series, every
particle's trajectory and the files .save() writes; bad input raises the command line's
message; progress is reported and an exception of it stops the swarm."""
import os
import tempfile
import unittest

import numpy as np

import bubbledem
from cli import check_progress_stops, cli_error, read_csv_columns, read_json, run_cli, scratch

# Three particles, the second (110 um) landing on the first (100 um) on the bubble's top, for 0.06 s.
EXPERIMENT = """[run]
max_time_s = 0.06
[swarm]
count = 3
positions_um = [[0, 0, 800], [5, 0, 950], [0, 300, 1000]]
sample_interval_s = 0.01
"""
SETTINGS = {"swarm.friction_coefficient": 0.5, "swarm.diameters_um": [100, 110, 80],
            "film.model": "surface"}
ARGS = ["--set", "swarm.friction_coefficient=0.5", "--set", "swarm.diameters_um=[100, 110, 80]",
        "--set", "film.model=\"surface\""]


def without_wall_times(summary):
    s = dict(summary, cost={k: v for k, v in summary["cost"].items() if not k.startswith("wall_time")})
    s["particles"] = [{k: v for k, v in p.items() if k != "wall_time_s"} for p in summary["particles"]]
    return s


def write(directory, name, text):
    path = os.path.join(directory, name)
    with open(path, "w") as f:
        f.write(text)
    return path


class SwarmEqualsCli(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.TemporaryDirectory(prefix="bubbledem_python_")
        cls.file = write(cls.dir.name, "three.toml", EXPERIMENT)
        cls.cli = os.path.join(cls.dir.name, "cli")
        code, _, err = run_cli("swarm", cls.file, *ARGS, "--vtk", "--out", cls.cli)
        assert code == 0, err
        cls.swarm = bubbledem.swarm(cls.file, settings=SETTINGS)

    @classmethod
    def tearDownClass(cls):
        cls.dir.cleanup()

    def test_summary_is_the_command_lines(self):
        cli = read_json(os.path.join(self.cli, "swarm.json"))
        mine = self.swarm.summary
        self.assertEqual(without_wall_times(mine), without_wall_times(cli))
        self.assertEqual(mine["count"], 3)
        self.assertEqual(mine["swarm"]["pair"]["friction_coefficient"], 0.5)
        self.assertEqual(mine["parameters"]["film.model"], "surface")
        self.assertGreater(max(self.swarm.series["contacts"]), 0)  # the second lands on the first

    def test_series_is_series_csv(self):
        cli = read_csv_columns(os.path.join(self.cli, "series.csv"))
        series = self.swarm.series
        self.assertEqual(list(series), list(cli))
        for name, column in series.items():
            if column.dtype == np.float64:
                self.assertEqual(["%.10g" % v for v in column], cli[name], name)
            else:
                self.assertEqual(column.dtype, np.int64, name)
                self.assertEqual([str(v) for v in column], cli[name], name)
        self.assertIs(self.swarm.series, series)

    def test_particles_are_the_rows_of_trajectories_csv(self):
        cli = read_csv_columns(os.path.join(self.cli, "trajectories.csv"))
        particles = self.swarm.particles
        self.assertEqual(len(particles), 3)
        self.assertIs(self.swarm.particles, particles)
        for i, run in enumerate(particles):
            rows = [k for k, p in enumerate(cli["particle"]) if p == str(i)]
            t = run.trajectory
            self.assertEqual(["particle"] + list(t), list(cli))
            for name in ("t_s", "x_m", "z_m", "h_m"):
                self.assertEqual(["%.10g" % v for v in t[name]], [cli[name][k] for k in rows], name)
            mine = self.swarm.summary["particles"][i]
            self.assertEqual(run.summary["end_reason"], mine["end_reason"])
            self.assertEqual(run.summary["steps"], mine["steps"])

    def test_save_writes_the_command_lines_files(self):
        out = os.path.join(scratch(self), "py", "swarm")
        self.swarm.save(out, vtk=True)
        self.assertEqual(sorted(os.listdir(out)), sorted(os.listdir(self.cli)))
        for name in ("series.csv", "trajectories.csv", "experiment.toml"):
            with open(os.path.join(out, name), "rb") as a, open(os.path.join(self.cli, name), "rb") as b:
                self.assertEqual(a.read(), b.read(), name)
        self.assertEqual(sorted(os.listdir(os.path.join(out, "vtk"))),
                         sorted(os.listdir(os.path.join(self.cli, "vtk"))))
        again = bubbledem.swarm(os.path.join(out, "experiment.toml"))
        self.assertEqual(without_wall_times(again.summary), without_wall_times(self.swarm.summary))

    def test_a_particle_saves_as_simulate_does(self):
        out = os.path.join(scratch(self), "p0")
        self.swarm.particles[0].save(out)
        self.assertEqual(sorted(os.listdir(out)), ["experiment.toml", "summary.json", "trajectory.csv"])
        self.assertEqual(read_json(os.path.join(out, "summary.json"))["steps"],
                         self.swarm.summary["particles"][0]["steps"])


class SwarmInputsAndProgress(unittest.TestCase):
    def setUp(self):
        self.file = write(scratch(self), "three.toml", EXPERIMENT)

    def test_bad_input_raises_the_command_lines_message(self):
        for args, settings in [
            (["--set", "swarm.restitution=1.5"], {"swarm.restitution": 1.5}),
            (["--set", "swarm.count=4"], {"swarm.count": 4}),
            (["--set", "swarm.colour=3"], {"swarm.colour": 3}),
            (["--set", "swarm.positions_um=[[0, 0, 800], [10, 0, 800], [0, 300, 1000]]"],
             {"swarm.positions_um": [[0, 0, 800], [10, 0, 800], (0, 300, 1000)]}),
            (["--set", "particle.diameter_um=-1"], {"particle.diameter_um": -1}),
        ]:
            with self.subTest(args=args):
                out = os.path.join(scratch(self), "out")
                expected = cli_error("swarm", self.file, *args, "--out", out)
                with self.assertRaises(ValueError) as e:
                    bubbledem.swarm(self.file, settings=settings)
                self.assertEqual(str(e.exception), expected)
        plain = write(scratch(self), "plain.toml", "[run]\nmax_time_s = 1\n")
        with self.assertRaisesRegex(ValueError, r"plain.toml: a swarm experiment needs a \[swarm\] table"):
            bubbledem.swarm(plain)
        with self.assertRaisesRegex(TypeError, "swarm.positions_um"):
            bubbledem.swarm(self.file, settings={"swarm.positions_um": [[0, 0, {}]]})

    def test_progress_sees_the_simulated_time_grow(self):
        calls = []
        s = bubbledem.swarm(self.file, progress=lambda t_s, captured, active: calls.append((t_s, captured, active)))
        self.assertGreater(len(calls), 10)
        self.assertEqual([c[0] for c in calls], sorted(c[0] for c in calls))
        self.assertTrue(all(0 <= c[1] <= 3 and 0 <= c[2] <= 3 for c in calls))
        self.assertLessEqual(calls[-1][0], s.series["t_s"][-1])

    def test_an_exception_of_progress_stops_the_swarm_and_is_raised(self):
        check_progress_stops(self, lambda progress: bubbledem.swarm(self.file, progress=progress), 3)

if __name__ == "__main__":
    unittest.main()
