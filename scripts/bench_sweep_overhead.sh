#!/usr/bin/env bash
# The runner's overhead: RUNS jobs of about SECONDS each (the memetic search on paper102 with
# that time limit, seeds 1..RUNS) through GNU parallel with JOBS at a time. Prints the sweep's
# wall time against the runs' own time (the sum of the records' wall_seconds, from each
# command's start to its record) divided by JOBS.
# BATCH jobs go to one duet process (sweep local --batch: it loads duet once and forks per job).
# Usage: scripts/bench_sweep_overhead.sh [RUNS (200)] [SECONDS (0.5)] [JOBS (2)] [BATCH (1)]
set -euo pipefail
duet=${DUET:-./build/app/duet}
runs=${1:-200}
seconds=${2:-0.5}
jobs=${3:-2}
batch=${4:-1}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
here=$(cd "$(dirname "$0")/.." && pwd)
cat >"$tmp/spec.json" <<SPEC
{"name": "overhead",
 "instances": [{"file": "$here/instances/paper102.json"}],
 "methods": [{"name": "memetic", "solve": {"method": "memetic"}}],
 "seeds": "1..$runs",
 "time_limits": [$seconds],
 "record": {"plan": false}}
SPEC
"$duet" sweep plan "$tmp/spec.json" --out "$tmp/d" >/dev/null
# The relation cache is built once beforehand, as a sweep's first run would.
"$duet" info "$here/instances/paper102.json" --cache-dir "$tmp/d/cache" >/dev/null
start=$(date +%s.%N)
"$duet" sweep local "$tmp/d" --jobs "$jobs" --batch "$batch" >/dev/null 2>"$tmp/err"
end=$(date +%s.%N)
"$duet" sweep report "$tmp/d" --csv >/dev/null 2>&1
# The runs' process times as GNU parallel measured them (spawn to exit, column JobRuntime).
proc=$(awk -F'\t' 'NR > 1 { t += $4 } END { printf "%.2f", t }' "$tmp/d/logs/parallel.joblog")
awk -F, -v start="$start" -v end="$end" -v jobs="$jobs" -v runs="$runs" -v proc="$proc" -v batch="$batch" '
  NR == 1 { for (k = 1; k <= NF; ++k) col[$k] = k; next }
  { own += $col["wall_seconds"]; cpu += $col["cpu_seconds"]; n += 1 }
  END {
    wall = end - start; ideal = own / jobs
    printf "%d runs (%d records), %d at a time, batches of %d: sweep wall %.2f s; runs %.2f s in all (mean %.3f s, CPU %.3f s); own time / %d = %.2f s; overhead %.1f %%\n",
      runs, n, jobs, batch, wall, own, own / n, cpu / n, jobs, ideal, 100 * (wall / ideal - 1)
    printf "processes (GNU parallel job log, a batch one process): %.2f s in all, mean %.3f s; / %d = %.2f s; overhead %.1f %%\n",
      proc, proc / n, jobs, proc / jobs, 100 * (wall / (proc / jobs) - 1)
  }' "$tmp/d/report/runs.csv"
