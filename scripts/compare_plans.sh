#!/usr/bin/env bash
# Runs every solve method of two duet binaries on the same small cells with the same seeds and
# deterministic limits (no clock), and compares the plan files byte for byte: every method on
# two-arm cells, the K-arm methods (relaxation, memetic) on a three-arm line and a four-arm
# table. For a change that must not move a result:
# `scripts/compare_plans.sh OLD_DUET NEW_DUET [WORKDIR]`.
# Prints one line per run (same / DIFFERENT) and exits 1 if any plan differs.
set -euo pipefail
old=$1 new=$2
dir=${3:-$(mktemp -d)}
mkdir -p "$dir"
"$new" generate random --tasks 40 --seed 3 --out "$dir/r40.json" >/dev/null
"$new" generate random --tasks 40 --seed 4 --restricted 0.3 --out "$dir/r40r.json" >/dev/null
here=$(cd "$(dirname "$0")/.." && pwd)
instances=("$here/instances/paper102.json" "$dir/r40.json" "$dir/r40r.json")
methods=(sync-ga paper exact relaxation memetic)
status=0
# Runs `duet ARGS` with both binaries into TAG.old.json and TAG.new.json and compares them.
compare() {
  local tag=$1
  shift
  "$old" "$@" --out "$dir/$tag.old.json" >/dev/null 2>"$dir/$tag.old.err" || true
  "$new" "$@" --out "$dir/$tag.new.json" >/dev/null 2>"$dir/$tag.new.err" || true
  if cmp -s "$dir/$tag.old.json" "$dir/$tag.new.json"; then
    echo "same      $tag"
  else
    echo "DIFFERENT $tag"
    status=1
  fi
}
for inst in "${instances[@]}"; do
  for m in "${methods[@]}"; do
    for seed in 1 2; do
      args=(solve "$inst" --method "$m" --seed "$seed" --generations 20 --plans 8 --quiet)
      [[ $m == memetic ]] && args+=(--children 150)
      compare "$(basename "$inst" .json)-$m-$seed" "${args[@]}"
    done
  done
done
# K arms: the methods that plan them, small cells (the exact re-timing of the best plan is
# bounded by the clock only beyond what these cells need).
"$new" generate line --arms 3 --tasks 30 --seed 5 --out "$dir/line3.json" >/dev/null
"$new" generate table --tasks 32 --seed 6 --out "$dir/table4.json" >/dev/null
for inst in "$dir/line3.json" "$dir/table4.json"; do
  for m in relaxation memetic; do
    for seed in 1 2; do
      args=(solve "$inst" --method "$m" --seed "$seed" --quiet)
      [[ $m == memetic ]] && args+=(--children 40)
      compare "$(basename "$inst" .json)-$m-$seed" "${args[@]}"
    done
  done
done
exit $status
