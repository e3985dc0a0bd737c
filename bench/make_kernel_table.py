#!/usr/bin/env python3
"""Turns kernel_bench's JSON output into the markdown table of results/kernel-benchmarks.md.

usage: python3 bench/make_kernel_table.py kernel.json > table.md
With repetitions in the JSON, each time is the best repetition.
Times are CPU time per grasp (hull + Q_eps + 4 Q_w; "ours + n_facets" adds the merged facet
count that the CLI reports); ratios are baseline time / our time, measured in the same run.
"""
import json
import sys


def main(path):
    data = json.load(open(path))
    rows = {}
    labels = {}
    for b in data["benchmarks"]:
        if b.get("run_type") == "aggregate":
            continue
        kind, case = b["name"].split("/", 1)
        unit = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]]
        # With --benchmark_repetitions, the best repetition (least disturbed by the machine).
        t = b["cpu_time"] * unit
        row = rows.setdefault(case, {})
        row[kind] = min(t, row.get(kind, t))
        if kind == "qhull_fast":
            labels[case] = b.get("label", "").replace("options=", "")
    ctx = data["context"]
    print(f"Machine: {ctx.get('host_name', '?')}, {ctx['num_cpus']} CPUs at {ctx['mhz_per_cpu']} MHz "
          f"(benchmark library {ctx.get('library_build_type', '?')} build), {ctx['date']}")
    print()
    print("| case | ours (µs) | grasps/s (1 core) | ours + n_facets (µs) | Qhull fastest correct (µs) | options | "
          "ratio | ratio with n_facets | Qhull GraspIt opts (µs) | ratio | GLPK LP, 4 Q_w only (µs) | ratio |")
    print("|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|")
    for case, r in rows.items():
        ours = r["ours"]
        counted = r.get("ours_with_facet_count")
        fast = r.get("qhull_fast")
        gi = r.get("qhull_graspit")
        lp = r.get("lp_glpk_qw_only")
        # Two decimals below 10 µs, where one would hide the differences that matter.
        fmt = lambda v: "–" if v is None else f"{v:,.2f}" if v < 10 else f"{v:,.1f}"
        ratio = lambda v, base=ours: f"{v / base:.1f}x" if v is not None and base else "–"
        print(f"| {case} | {fmt(ours)} | {1e6 / ours:,.0f} | {fmt(counted)} | {fmt(fast)} | `{labels.get(case, '')}` | "
              f"{ratio(fast)} | {ratio(fast, counted)} | {fmt(gi)} | {ratio(gi)} | {fmt(lp)} | {ratio(lp)} |")

if __name__ == "__main__":
    main(sys.argv[1])
