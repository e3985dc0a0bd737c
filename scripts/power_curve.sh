#!/usr/bin/env bash
# A power curve from the SYNTHETIC trials generator: with the reference paper's design (6 subjects
# x 80 trials), how large must the adaptation of blocked grasps be for gwsweep's analyses to detect
# it, when mu is only known to lie in [MU_LO, MU_HI] and the markers are off by SIGMA mm?
#
#   bash scripts/power_curve.sh [SEEDS] [MU_LO] [MU_HI] [SIGMA]     (defaults: 10 0.3 0.7 2)
#
# For each adaptation in ADAPTATIONS and each of SEEDS data sets (the bundled design with another
# seed), it synthesizes the trials, runs a study with mu uniform in [MU_LO, MU_HI] per finger and
# marker noise SIGMA (5 replicates per trial), and analyzes two of the paper's conclusions for one
# disturbance (DISTURBANCE, default D1), pooled over subjects: blocked grasps resist it better than
# the random grasps lifted against it (Table 2), and the rest of its blocks better than their first
# trials (Table 3); both on the resistance 1/Q_w of the applied disturbance. Power = the share of data sets whose 95% interval
# of B - A lies above 0. Needs build/cli/gwsweep (bash scripts/build.sh) and python3 (CSV).
set -euo pipefail
cd "$(dirname "$0")/.."
seeds="${1:-10}"
mu_lo="${2:-0.3}"
mu_hi="${3:-0.7}"
sigma="${4:-2}"
adaptations=(${ADAPTATIONS:-0 0.1 0.25 0.5 1})
disturbance="${DISTURBANCE:-D1}"   # the conclusion tested: for this disturbance
gwsweep="${GWSWEEP:-$PWD/build/cli/gwsweep}"   # GWSWEEP=... to use another build
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
objects="$PWD/examples/objects/reference_apparatus.toml"

# mu: fixed when MU_LO = MU_HI, else uniform per finger and sample.
if [[ "$mu_lo" == "$mu_hi" ]]; then
  mu_line="mu = $mu_lo"
else
  mu_line="mu = {dist = \"uniform\", lo = $mu_lo, hi = $mu_hi}"
fi

cat > "$work/analyses.toml" <<TOML
[analysis]
resamples = 1000
permutations = 1000
[[analysis.compare]]
name = "blocked_vs_random"
metric = "q_w_applied"
by = ["disturbance"]
factor = "condition"
a = "random"
b = "blocked"
[[analysis.compare]]
name = "rest_vs_first"
metric = "q_w_applied"
by = ["disturbance"]
a = {condition = "blocked", position_in_block = "1"}
b = {condition = "blocked", position_in_block = {not = "1"}}
TOML

printf 'disturbance %s, mu uniform in [%s, %s], marker sigma %s mm\n' "$disturbance" "$mu_lo" "$mu_hi" "$sigma"
printf 'adaptation  seeds  power(blocked>random)  power(rest>first)\n'
for adaptation in "${adaptations[@]}"; do
  detected_2=0
  detected_3=0
  for ((s = 1; s <= seeds; ++s)); do
    sed -e "s|^seed = .*|seed = $((1000 + s))|" \
        -e "s|^object = .*|object = \"$objects\"|" \
        -e "s|^adaptation = .*|adaptation = $adaptation|" \
        examples/trials/reference_design.toml > "$work/design.toml"
    "$gwsweep" synthesize-trials "$work/design.toml" --out "$work/trials.csv"
    cat > "$work/study.toml" <<TOML
seed = $s
object = "$objects"
[contact]
model = "sfc"
patch_radius = 6.0
[space]
kind = "slice"
[grasp]
trials = "$work/trials.csv"
replicates = 5
[perturb]
marker_sigma = $sigma
$mu_line
[output]
facet_count = false
TOML
    "$gwsweep" run "$work/study.toml" --out "$work/results.parquet" --quiet
    "$gwsweep" analyze "$work/results.parquet" --analyses "$work/analyses.toml" --out "$work/a.csv" > /dev/null
    # Detected: the interval of B - A lies above 0 (the direction the paper found).
    read -r d2 d3 < <(python3 -c '
import csv, sys
rows = [r for r in csv.DictReader(l for l in open(sys.argv[1]) if not l.startswith("#"))]
above = lambda name: int(any(r["analysis"] == name and r["group"] == sys.argv[2] and r["ci_low"]
                            and float(r["ci_low"]) > 0 for r in rows))
print(above("blocked_vs_random"), above("rest_vs_first"))' "$work/a.csv" "disturbance=$disturbance")
    detected_2=$((detected_2 + d2))
    detected_3=$((detected_3 + d3))
  done
  printf '%-10s  %5d  %21s  %17s\n' "$adaptation" "$seeds" \
    "$(awk "BEGIN{printf \"%.2f\", $detected_2 / $seeds}")" "$(awk "BEGIN{printf \"%.2f\", $detected_3 / $seeds}")"
done
