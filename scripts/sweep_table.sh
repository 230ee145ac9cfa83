#!/usr/bin/env bash
# Reruns a benchmark table from scratch: plans the sweep SPEC into a fresh folder (DIR, default
# sweeps/NAME), runs every job with GNU parallel (JOBS at a time), checks every record (plans
# verified again, bounds against makespans) and writes the report: CSV files and figures in
# DIR/report, and the Markdown tables into each DOCUMENT's <!-- sweep:NAME --> block (DOC:runs
# adds one row per run, DOC:brief keeps only the side-by-side table), each block stamped with
# the records' commit and date and this command (papers/formats.md, "Table stamps"). The
# documents' tables are this output, never edited by hand.
# Usage: scripts/sweep_table.sh SPEC [--jobs N] [--dir DIR] [DOCUMENT[:runs|:brief]...]
#   scripts/sweep_table.sh scripts/sweeps/search.json papers/search_benchmark.md:runs
set -euo pipefail
duet=${DUET:-./build/app/duet}
spec=${1:?usage: sweep_table.sh SPEC [--jobs N] [--dir DIR] [DOCUMENT[:runs|:brief]...]}
shift
jobs=2
jobs_flag=
dir=sweeps/$(basename "$spec" .json)
docs=()
while (($#)); do
  case $1 in
    --jobs) jobs=$2; jobs_flag=" --jobs $2"; shift 2 ;;
    --dir) dir=$2; shift 2 ;;
    *) docs+=("$1"); shift ;;
  esac
done
if [[ -e $dir ]]; then
  [[ -f $dir/sweep.json ]] || { echo "sweep_table.sh: $dir exists and is not a sweep folder" >&2; exit 1; }
  rm -rf "$dir"
fi
"$duet" sweep plan "$spec" --out "$dir"
start=$(date +%s.%N)
"$duet" sweep local "$dir" --jobs "$jobs"
end=$(date +%s.%N)
echo "sweep_table.sh: $(awk -v a="$start" -v b="$end" 'BEGIN {printf "%.0f", b - a}') s with $jobs jobs at a time" >&2
"$duet" sweep report "$dir" --csv --figures
for doc in ${docs[@]+"${docs[@]}"}; do
  command="scripts/sweep_table.sh $spec$jobs_flag $doc"
  case $doc in
    *:runs) "$duet" sweep report "$dir" --runs --update "${doc%:runs}" --command "$command" ;;
    *:brief) "$duet" sweep report "$dir" --brief --update "${doc%:brief}" --command "$command" ;;
    *) "$duet" sweep report "$dir" --update "$doc" --command "$command" ;;
  esac
done
