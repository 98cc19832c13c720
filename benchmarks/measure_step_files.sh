#!/usr/bin/env bash
# Per-step data against --no-steps (README "Benchmarks"): the paper's simulated study, 2 × 30
# runs, with and without the per-step CSVs, each into a new folder, by the CLI's own timing
# (its last line). Each round runs every ACRL_CLI given with and without steps, so that two
# builds alternate on a noisy machine; prints each one's medians and their ratio.
# Usage: measure_step_files.sh JOBS ROUNDS ACRL_CLI [ACRL_CLI...]
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 JOBS ROUNDS ACRL_CLI [ACRL_CLI...]" >&2; exit 2; }
jobs=$1
rounds=$2
shift 2
work=$(mktemp -d /tmp/acrl-step-files-XXXXXX)
trap 'rm -rf "$work"' EXIT

seconds() {  # seconds CLI [--no-steps]: one batch's time, in a new folder
  rm -rf "$work/out"
  "$1" batch --conditions simC,simCF --runs 30 --seed 1 --jobs "$jobs" ${2:+"$2"} \
    --out "$work/out" 2>&1 | tail -1 | cut -d' ' -f1
}
median() { sort -n | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }

for _ in $(seq "$rounds"); do
  for i in $(seq $#); do
    cli=${!i}
    echo "$i $(seconds "$cli" --no-steps) $(seconds "$cli")" >>"$work/times"
  done
done
for i in $(seq $#); do
  without=$(awk -v i="$i" '$1 == i {print $2}' "$work/times" | median)
  with=$(awk -v i="$i" '$1 == i {print $3}' "$work/times" | median)
  printf '%s, --jobs %s, %s rounds: --no-steps %s s, with steps %s s, ratio %.3f (with steps: %s)\n' \
    "${!i}" "$jobs" "$rounds" "$without" "$with" "$(echo "$without / $with" | bc -l)" \
    "$(awk -v i="$i" '$1 == i {printf "%s ", $3}' "$work/times")"
done
