#!/usr/bin/env bash
# The README's first command: install, build, and run gwsweep on the bundled examples: the main
# job (a Monte Carlo study of a tripod grasp on the reference apparatus, 8,000 samples written to
# Parquet), its bootstrap summary, and a one-shot evaluation of three hand-made grasps.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
gwsweep=build/cli/gwsweep
out="${GWSWEEP_DEMO_OUT:-build/tripod.parquet}"
echo "== gwsweep run examples/studies/reference_tripod_study.toml --out $out"
"$gwsweep" run examples/studies/reference_tripod_study.toml --out "$out"
echo "== gwsweep summarize $out --by grid_mu --metrics q_eps,q_w_D1,q_w_D4"
"$gwsweep" summarize "$out" --by grid_mu --metrics q_eps,q_w_D1,q_w_D4
echo "== gwsweep eval examples/grasps/tripod_sphere.csv (a 200 g weight, a 50 N*mm twist)"
"$gwsweep" eval examples/grasps/tripod_sphere.csv --torque-scale 40 \
  --disturbance 0,0,-1.962,0,0,0 --disturbance 0,0,0,0,0,50
