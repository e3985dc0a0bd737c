"""What the Python tests share: the gwsweep program to compare with, the source tree's examples,
and a reader for the CSV tables that ``gwsweep eval`` and ``summarize --out`` write.

ctest sets GWSWEEP_CLI (the built program), GWSWEEP_SOURCE_DIR and PYTHONPATH (the build's
python/ folder, where the package is assembled); docs/python.md says how to run them by hand.
"""

import csv
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("GWSWEEP_SOURCE_DIR",
                                         pathlib.Path(__file__).resolve().parents[2]))
EXAMPLES = SOURCE_DIR / "examples"
ERROR_PREFIX = "gwsweep: error: "


def cli_path():
    path = os.environ.get("GWSWEEP_CLI")
    if not path or not os.access(path, os.X_OK):
        # A failure, not a skip: every comparison with the program would silently vanish.
        pytest.fail("GWSWEEP_CLI must name the built gwsweep program (ctest sets it)")
    return path


def run_cli(*args, check=True):
    """Runs gwsweep with `args`; returns the CompletedProcess (text)."""
    done = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError("gwsweep %s failed: %s" % (" ".join(map(str, args)), done.stderr))
    return done


def cli_error(*args):
    """The message of the one error line gwsweep prints for `args`, without its prefix."""
    done = run_cli(*args, check=False)
    assert done.returncode != 0, "gwsweep %s should have failed" % (args,)
    lines = done.stderr.splitlines()
    assert len(lines) == 1 and lines[0].startswith(ERROR_PREFIX), done.stderr
    return lines[0][len(ERROR_PREFIX):]


def parse_table(text):
    """A CSV table as a list of dicts of strings, in row order; '#' lines (summarize's
    provenance) are skipped."""
    lines = [line for line in text.splitlines() if not line.startswith("#")]
    return list(csv.DictReader(lines))


def number(text):
    """A table's number as the double it was printed from (shortest round-trip text, 'inf')."""
    return float(text)


def read_grasps_csv(path):
    """A grasps CSV as {grasp: (points, normals, mu or None)} lists, in file order."""
    grasps = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            points, normals, mus = grasps.setdefault(row["grasp"], ([], [], []))
            points.append([float(row[c]) for c in ("x", "y", "z")])
            normals.append([float(row[c]) for c in ("nx", "ny", "nz")])
            if "mu" in row:
                mus.append(float(row["mu"]))
    return grasps


def same_double(a, b):
    """Equal as doubles, to the last bit (inf equal to inf, 0.0 and -0.0 told apart)."""
    import math
    import struct
    return struct.pack("<d", float(a)) == struct.pack("<d", float(b)) or (
        math.isnan(a) and math.isnan(b))
