"""Shared by the Python tests: the command line beside the module, and scratch directories.

ctest sets BUBBLEDEM_BINARY (build/bubbledem), BUBBLEDEM_SOURCE_DIR and PYTHONPATH=build/python.
"""
import csv
import json
import os
import subprocess
import tempfile

BINARY = os.environ["BUBBLEDEM_BINARY"]
SOURCE_DIR = os.environ["BUBBLEDEM_SOURCE_DIR"]


def run_cli(*args, env=None):
    """(exit code, stdout, stderr) of `bubbledem ARGS`."""
    p = subprocess.run([BINARY, *args], capture_output=True, text=True, env=env)
    return p.returncode, p.stdout, p.stderr


def cli_error(*args):
    """The message of a refused command: stderr without 'bubbledem: error: '; exit code 2."""
    code, _, err = run_cli(*args)
    assert code == 2, f"exit {code} for {args}: {err}"
    prefix = "bubbledem: error: "
    assert err.startswith(prefix) and err.endswith("\n"), err
    return err[len(prefix):-1]


def scratch(test):
    """A fresh directory removed when the test case ends."""
    d = tempfile.TemporaryDirectory(prefix="bubbledem_python_")
    test.addCleanup(d.cleanup)
    return d.name


def read_csv_columns(path):
    """trajectory.csv as {column: [text, ...]}, the fields exactly as written."""
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [r[i] for r in body] for i, name in enumerate(header)}


def read_json(path):
    with open(path) as f:
        return json.load(f)


def check_progress_stops(test, run, after):
    """run(progress) with a progress callable that raises at its call number `after`: the
    exception comes back out of run and no call follows it."""
    calls = []

    def stop(*args):
        calls.append(args)
        if len(calls) == after:
            raise KeyboardInterrupt(f"stopped at call {after}")

    with test.assertRaisesRegex(KeyboardInterrupt, f"stopped at call {after}"):
        run(stop)
    test.assertEqual(len(calls), after)
