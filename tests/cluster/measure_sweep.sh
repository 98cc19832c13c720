#!/usr/bin/env bash
# Sweep throughput, locally and through the one-node cluster of start_local_slurm.sh (README,
# "Running on a cluster"): the same plan run by `sweep run --jobs JOBS` and by
# `sweep slurm --chunk K --submit` for each K given, timed from the command to the last task
# done, the local run again at the end. Prints wall times, runs per second and the cost of each
# array task beyond the (first) local run.
# Usage: measure_sweep.sh ACRL_CLI JOBS K... (as root); the plan is the README's 2,000 runs.
set -euo pipefail
[ $# -ge 3 ] || { echo "usage: $0 ACRL_CLI JOBS K..." >&2; exit 2; }
cli=$(realpath "$1")
jobs=$2
shift 2
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d /tmp/acrl-measure-XXXXXX)
trap '"$here/stop_local_slurm.sh" "$work/cluster"; rm -rf "$work"' EXIT

plan() {
  "$cli" sweep plan --grid thresholdRad=0.03,0.05,0.08,0.1,0.12 --grid smear=0.01,0.1,0.5,0.9 \
    --conditions simC,simCF --runs 50 --seed 1 --out "$1" >/dev/null
}
now() { date +%s.%N; }

run_local() {  # run_local DIR: sets local_s
  plan "$1"
  tasks=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["tasks"]))' \
    "$1/plan.json")
  local t0 t1
  t0=$(now)
  "$cli" sweep run "$1" --jobs "$jobs" 2>/dev/null
  t1=$(now)
  local_s=$(echo "$t1 - $t0" | bc -l)
  printf 'local, --jobs %s: %d runs in %.2f s, %.0f runs/s, %.1f ms of a core per task\n' \
    "$jobs" "$tasks" "$local_s" "$(echo "$tasks / $local_s" | bc -l)" \
    "$(echo "$local_s * $jobs * 1000 / $tasks" | bc -l)"
}
uptime
run_local "$work/local"

eval "$("$here/start_local_slurm.sh" "$work/cluster")"
for k in "$@"; do
  dir="$work/slurm-$k"
  plan "$dir"
  t0=$(now)
  id=$("$cli" sweep slurm "$dir" --chunk "$k" --submit 2>/dev/null)
  # until scontrol answers with no array task pending or running (a busy slurmctld may not);
  # each look costs slurmctld and munged a few ms of the cores the tasks run on, so look twice
  # a second (at most 0.5 s late) rather than twenty times (which slowed the tasks by half)
  while ! states=$(scontrol -o show job "$id" 2>/dev/null) ||
    grep -qE 'JobState=(PENDING|RUNNING|CONFIGURING|COMPLETING)' <<<"$states"; do
    sleep 0.5
  done
  t1=$(now)
  "$cli" sweep status "$dir" || { echo "slurm --chunk $k: tasks not done" >&2; exit 1; }
  s=$(echo "$t1 - $t0" | bc -l)
  n=$(( (tasks + k - 1) / k ))
  printf 'slurm, --chunk %s: %d array tasks, %.2f s, %.0f runs/s, %.2fx local, ' \
    "$k" "$n" "$s" "$(echo "$tasks / $s" | bc -l)" "$(echo "$s / $local_s" | bc -l)"
  printf '%.3f s of a core more per array task\n' \
    "$(echo "($s - $local_s) * $jobs / $n" | bc -l)"
done
run_local "$work/local-again"  # the machine may be busier or quieter now
uptime
