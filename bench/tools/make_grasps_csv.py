#!/usr/bin/env python3
"""Writes a grasps CSV of random tripods on a sphere, for the CLI benchmarks of `gwsweep eval`.

Each grasp is three contacts at uniform random points of a sphere of radius 40 mm centred at the
origin, with the inward normal (towards the centre). Deterministic for a given --seed, so two
builds can be timed on the same file.

  python3 bench/tools/make_grasps_csv.py --grasps 200000 --out /tmp/tripods.csv
"""
import argparse
import math
import random


def unit_vector(rng):
    while True:
        v = [rng.gauss(0.0, 1.0) for _ in range(3)]
        n = math.sqrt(sum(c * c for c in v))
        if n > 1e-9:
            return [c / n for c in v]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--grasps", type=int, default=200000)
    parser.add_argument("--contacts", type=int, default=3)
    parser.add_argument("--radius", type=float, default=40.0)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    rng = random.Random(args.seed)
    with open(args.out, "w", newline="\n") as f:
        f.write("grasp,x,y,z,nx,ny,nz\n")
        for g in range(args.grasps):
            for _ in range(args.contacts):
                u = unit_vector(rng)
                p = [args.radius * c for c in u]
                f.write("g%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n" % (g, *p, *(-c for c in u)))


if __name__ == "__main__":
    main()
