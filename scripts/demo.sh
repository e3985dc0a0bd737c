#!/usr/bin/env bash
# The README's first command: install, build, and run gwsweep's main job on the bundled examples:
# the reference paper's whole analysis of a data set of trials (SYNTHETIC: 6 subjects x 80 trials,
# examples/trials/reference_trials.csv) and how its conclusions move with mu and marker noise
# (153,600 samples, then the analyses' verdicts); then the single-grasp study with its bootstrap
# summary, a one-shot evaluation of three hand-made grasps, and the HTML report of that study.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
gwsweep=build/cli/gwsweep
trials="${GWSWEEP_DEMO_TRIALS_OUT:-build/trials.parquet}"
echo "== gwsweep run examples/studies/reference_trials_study.toml --out $trials"
"$gwsweep" run examples/studies/reference_trials_study.toml --out "$trials"
echo "== gwsweep analyze $trials --verdicts   (full tables: without --verdicts)"
"$gwsweep" analyze "$trials" --verdicts

out="${GWSWEEP_DEMO_OUT:-build/tripod.parquet}"
echo "== gwsweep run examples/studies/reference_tripod_study.toml --out $out"
"$gwsweep" run examples/studies/reference_tripod_study.toml --out "$out"
echo "== gwsweep summarize $out --by grid_mu --metrics q_eps,q_w_D1,q_w_D4"
"$gwsweep" summarize "$out" --by grid_mu --metrics q_eps,q_w_D1,q_w_D4
echo "== gwsweep eval examples/grasps/tripod_sphere.csv (a 200 g weight, a 50 N*mm twist)"
"$gwsweep" eval examples/grasps/tripod_sphere.csv --torque-scale 40 \
  --disturbance 0,0,-1.962,0,0,0 --disturbance 0,0,0,0,0,50
echo "== gwsweep eval --markers examples/markers/tripod_markers_sphere.csv --object ... --disturbance-set two_weights"
echo "   (the worst of all 45 placements of 2 weights in 10 bins; first 8 columns)"
"$gwsweep" eval --markers examples/markers/tripod_markers_sphere.csv \
  --object examples/objects/reference_apparatus.toml --disturbance-set two_weights | cut -d, -f1-8
report="${out%.parquet}.html"
echo "== gwsweep report $out --out $report"
"$gwsweep" report "$out" --out "$report"
echo "report of the bundled study: $(realpath "$report")  (open it in any browser; it needs no network)"
