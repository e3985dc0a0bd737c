#!/usr/bin/env python3
"""Times gwsweep.evaluate_batch against the C++ loop (bench/tools/grasp_loop.cpp) on the same
grasps, in one run, interleaved, and checks that both computed the same numbers.

  PYTHONPATH=build/python python3 bench/tools/python_batch_vs_cpp.py --build build \
      --grasps 100000 --threads 1,2 --rounds 5

Writes random tripods (bench/tools/make_grasps_csv.py) to a temporary grasps CSV; the C++ loop
reads it with the project's reader, Python with numpy (the same doubles: the file's numbers are
shortest round-trip text). Neither side's reading is timed; the Python time is the whole
evaluate_batch call (argument checks, contact building, the parallel loop, result arrays).
Reports per thread count the median seconds of each side and Python / C++.
"""
import argparse
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
# The disturbances of grasp_loop.cpp: weight, twist, push, tilt (N, N*mm).
DISTURBANCES = [[0, 0, -1.962, 0, 0, 0], [0, 0, 0, 0, 0, 50], [0.5, 0, 0, 0, 0, 0],
                [0, 0, 0, 20, 0, 0]]


def cpp_loop(binary, csv_path, threads, repeats):
    out = subprocess.run([binary, csv_path, str(threads), str(repeats)], check=True,
                         capture_output=True, text=True).stdout.split("\n")
    seconds = [float(line.split()[1]) for line in out if line.startswith("seconds")]
    checksum = [float(line.split()[1]) for line in out if line.startswith("checksum")][0]
    return seconds, checksum


def python_batch(gwsweep, points, normals, threads, repeats):
    seconds = []
    for _ in range(repeats):
        start = time.perf_counter()
        r = gwsweep.evaluate_batch(points, normals, mu=0.5, torque_scale=40, space="projection",
                                   disturbances=DISTURBANCES, threads=threads)
        seconds.append(time.perf_counter() - start)
    q_w = r["q_w"]
    # Summed in the C++ loop's order (q_eps by grasp, then the finite Q_w row by row), so the
    # checksums agree exactly when every number does.
    total = 0.0
    for v in r["q_eps"]:
        total += float(v)
    for v in q_w.ravel():
        if math.isfinite(v):
            total += float(v)
    return seconds, total


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--build", default="build")
    parser.add_argument("--grasps", type=int, default=100000)
    parser.add_argument("--threads", default="1,2")
    parser.add_argument("--rounds", type=int, default=5, help="interleaved rounds")
    parser.add_argument("--repeats", type=int, default=1, help="timed calls per side per round")
    args = parser.parse_args()
    sys.path.insert(0, os.path.join(args.build, "python"))
    import gwsweep

    binary = os.path.join(args.build, "bench", "grasp_loop")
    with tempfile.TemporaryDirectory() as folder:
        csv_path = os.path.join(folder, "tripods.csv")
        subprocess.run([sys.executable, os.path.join(HERE, "make_grasps_csv.py"), "--grasps",
                        str(args.grasps), "--out", csv_path], check=True)
        table = np.loadtxt(csv_path, delimiter=",", skiprows=1, usecols=range(1, 7))
        points = np.ascontiguousarray(table[:, :3].reshape(-1, 3, 3))
        normals = np.ascontiguousarray(table[:, 3:].reshape(-1, 3, 3))
        print("%d tripods, projection space (fz, tx, ty), pcwf 8 edges, %d disturbances" %
              (points.shape[0], len(DISTURBANCES)))
        print("%-8s %12s %12s %10s" % ("threads", "C++ loop s", "Python s", "Python/C++"))
        for threads in [int(t) for t in args.threads.split(",")]:
            cpp, py = [], []
            for _ in range(args.rounds):
                seconds, cpp_sum = cpp_loop(binary, csv_path, threads, args.repeats)
                cpp += seconds
                seconds, py_sum = python_batch(gwsweep, points, normals, threads, args.repeats)
                py += seconds
                if cpp_sum != py_sum:
                    sys.exit("checksums differ: C++ %r, Python %r" % (cpp_sum, py_sum))
            c, p = statistics.median(cpp), statistics.median(py)
            print("%-8d %12.4f %12.4f %10.3f" % (threads, c, p, p / c))
        print("checksums equal (%r)" % cpp_sum)


if __name__ == "__main__":
    main()
