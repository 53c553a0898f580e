"""study() from Python: the command line's files on all cores, progress reported to a callable
or a tqdm-like bar, an exception of the callback raised again; the GIL free while computing."""
import json
import os
import threading
import time
import unittest

import bubbledem
from cli import run_cli, scratch

STUDY = """[study]
name = "python"
shapes = ["sphere"]
theta_deg = [35.6, 55.4, 85.7]

[critical]
tolerance_um = 4
scan_step_um = 40
"""
OUTPUTS = ["study.csv", "summary.csv", "report.md", "study.json"]


def read(path):
    with open(path, "rb") as f:
        return f.read()


class Bar:
    """What study() uses of a tqdm bar."""
    def __init__(self):
        self.total, self.n, self.calls = None, 0, 0

    def update(self, n):
        self.n += n
        self.calls += 1


class StudyFromPython(unittest.TestCase):
    def setUp(self):
        self.dir = scratch(self)
        self.file = os.path.join(self.dir, "study.toml")
        with open(self.file, "w") as f:
            f.write(STUDY)

    def test_files_progress_and_totals(self):
        cli_out = os.path.join(self.dir, "cli")
        code, _, err = run_cli("study", self.file, "--out", cli_out, "--jobs", "1")
        self.assertEqual(code, 0, err)
        calls = []
        out = os.path.join(self.dir, "py")
        totals = bubbledem.study(self.file, out, jobs=2, progress=lambda d, t: calls.append((d, t)))
        for name in OUTPUTS:
            self.assertEqual(read(os.path.join(out, name)), read(os.path.join(cli_out, name)), name)
        def journal(d):  # its lines in id order, without their time stamps ("at")
            lines = [json.loads(l) for l in read(os.path.join(d, "journal.jsonl")).splitlines()]
            for l in lines:
                l.pop("at", None)
            return sorted(json.dumps(l, sort_keys=True) for l in lines)
        self.assertEqual(journal(out), journal(cli_out))
        self.assertEqual(calls, [(0, 3), (1, 3), (2, 3), (3, 3)])
        self.assertEqual((totals["cases"], totals["resumed"], totals["jobs"]), (3, 0, 2))
        self.assertEqual(totals["failed"], [])
        self.assertGreater(totals["trajectories"], 3)
        self.assertEqual(bubbledem.study(self.file, os.path.join(self.dir, "all"))["jobs"],
                         os.cpu_count())

    def test_a_tqdm_like_bar_and_a_resumed_study(self):
        out = os.path.join(self.dir, "py")
        bar = Bar()
        bubbledem.study(self.file, out, jobs=2, progress=bar)
        self.assertEqual((bar.total, bar.n, bar.calls), (3, 3, 4))
        again = Bar()
        totals = bubbledem.study(self.file, out, progress=again)  # all from the journal
        self.assertEqual(totals["resumed"], 3)
        self.assertEqual((again.total, again.n), (3, 3))

    def test_an_exception_of_the_callback_stops_the_study_and_is_raised(self):
        class Stop(Exception):
            pass

        def progress(done, total):
            if done == 1:
                raise Stop(f"stopped at {done} of {total}")

        out = os.path.join(self.dir, "py")
        with self.assertRaises(Stop) as e:
            bubbledem.study(self.file, out, jobs=1, progress=progress)
        self.assertEqual(str(e.exception), "stopped at 1 of 3")
        self.assertFalse(os.path.exists(os.path.join(out, "study.csv")))
        with open(os.path.join(out, "journal.jsonl")) as f:
            self.assertEqual(sum(1 for line in f if '"id"' in line), 1)
        self.assertEqual(bubbledem.study(self.file, out)["resumed"], 1)


class TheGilIsReleased(unittest.TestCase):
    def during(self, work):
        """How often the main thread ran Python code while `work` ran in another thread."""
        span = {}

        def worker():
            span["start"] = time.perf_counter()
            work()
            span["end"] = time.perf_counter()

        t = threading.Thread(target=worker)
        ticks = []
        t.start()
        while t.is_alive():
            ticks.append(time.perf_counter())
            time.sleep(0.001)
        t.join()
        return sum(1 for x in ticks if span["start"] < x < span["end"]), span["end"] - span["start"]

    def test_simulate_and_critical_run_without_the_gil(self):
        for name, work in [
            ("simulate", lambda: bubbledem.simulate(shape="irregular-e", x0_um=250,
                                                    settings={"film.model": "surface"})),
            ("critical", lambda: bubbledem.critical(shape="sphere", settings={"critical.tolerance_um": 4})),
        ]:
            with self.subTest(name=name):
                ticks, seconds = self.during(work)
                self.assertGreater(seconds, 0.1)
                self.assertGreater(ticks, 20, f"{name}: the main thread ran {ticks} times in {seconds:.2f} s")

    def test_the_probe_sees_a_call_that_holds_the_gil(self):
        ticks, seconds = self.during(lambda: sum(range(30_000_000)))  # C, holding the GIL
        self.assertGreater(seconds, 0.1)
        # The main thread may run a few times at the call's edges (a GIL switch interval, 5 ms,
        # between span["start"] and the C loop; more on a loaded machine: 4 seen with other
        # builds running), but nowhere near the > 20 a call without the GIL gives it.
        self.assertLess(ticks, 10)


if __name__ == "__main__":
    unittest.main()
