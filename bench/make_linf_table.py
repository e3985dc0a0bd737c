#!/usr/bin/env python3
"""Turns linf_bench's JSON output into the markdown table of results/linf-benchmarks.md.

usage: python3 bench/make_linf_table.py linf.json > table.md
Times are CPU time per grasp (Q_eps + 4 Q_w; "Q_eps alone": no disturbance) in microseconds; with
repetitions, the best one. Rays by the LP / by the hull and LP pivots are per grasp.
Ratios are taken between rows of the same run: L-inf / L1 (the issue asks for at most 3) and
Qhull on the enumerated sum / L-inf.
"""
import json
import sys


def main(path):
    data = json.load(open(path))
    rows = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        kind, case = b["name"].split("/", 1)
        case = case.split("/")[0]  # drop "/iterations:N"
        unit = {"ns": 1e-3, "us": 1.0, "ms": 1e3, "s": 1e6}[b["time_unit"]]
        t = b["cpu_time"] * unit
        row = rows.setdefault(case, {})
        if kind not in row or t < row[kind]["t"]:
            row[kind] = {"t": t, "b": b}
    print("| grasps | L-inf (ours) | L-inf, Q_eps alone | L1 (ours, targeted) | L-inf / L1 | "
          "Qhull on the enumerated sum | Qhull / L-inf | rays by the LP | rays by the hull | LP pivots | candidate points | facets of the sum (Qhull) | points of P | "
          "support points inserted | support queries | facets of P | facets created, L-inf | "
          "facets created, L1 |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    for case, row in rows.items():
        li, l1, qh = row.get("linf_ours"), row.get("l1_ours"), row.get("linf_qhull_enumerated")
        qe = row.get("linf_ours_q_eps_only")
        def us(x):
            return "-" if x is None else (f"{x['t'] / 1e3:.2f} ms" if x["t"] >= 1e3 else f"{x['t']:.1f} us")
        def c(x, k, fmt="{:.0f}"):
            return "-" if x is None or k not in x["b"] else fmt.format(x["b"][k])
        r1 = f"{li['t'] / l1['t']:.1f}x" if li and l1 else "-"
        r2 = f"{qh['t'] / li['t']:.0f}x" if li and qh else "-"
        qt = "-" if qh is None else f"{qh['t'] / 1e6:.2f} s"
        print(f"| {case} | {us(li)} | {us(qe)} | {us(l1)} | {r1} | {qt} | {r2} "
              f"| {c(li, 'rays_by_lp', '{:.2f}')} | {c(li, 'rays_by_hull', '{:.2f}')} "
              f"| {c(li, 'lp_pivots', '{:.1f}')} | {c(qh, 'candidate_points')} "
              f"| {c(qh, 'sum_facets')} | {c(li, 'points_of_P', '{:.1f}')} | {c(li, 'inserted', '{:.1f}')} "
              f"| {c(li, 'queries', '{:.1f}')} | {c(li, 'hull_facets')} | {c(li, 'facets_created')} "
              f"| {c(l1, 'facets_created')} |")


if __name__ == "__main__":
    main(sys.argv[1])
