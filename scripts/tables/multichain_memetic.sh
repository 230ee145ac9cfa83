#!/usr/bin/env bash
# The README's K-arm memetic table: `duet solve INSTANCE --seed S --time-limit 120` on the 3-arm
# line and the 4-arm table cell, seeds 1 and 2, two runs at a time (the relations cached
# beforehand), each plan checked by `duet verify`. Prints the table's Markdown.
# Usage: scripts/tables/multichain_memetic.sh   (about 5 minutes)
source "$(dirname "$0")/common.sh"
export DUET_CACHE_DIR=$work/cache
cells=(line3-150-s1 table4-200-s1)
for c in "${cells[@]}"; do "$duet" info "instances/$c.json" --json >"$work/$c.info"; done
for c in "${cells[@]}"; do
  for s in 1 2; do
    "$duet" solve "instances/$c.json" --seed "$s" --time-limit 120 --quiet --json --out "$work/$c-$s.plan" >"$work/$c-$s.json" &
  done
  wait
  for s in 1 2; do "$duet" verify "instances/$c.json" "$work/$c-$s.plan" --json >"$work/$c-$s.verify"; done
done
python3 - "$work" "${cells[@]}" <<'PY'
import json, sys
work, cells = sys.argv[1], sys.argv[2:]
print("| instance | seed | makespan | `duet verify` | timing | proven bound (method) | gap | timings | best found at |")
print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
for c in cells:
    arms = json.load(open(f"{work}/{c}.info"))["arms"]
    for s in (1, 2):
        r = json.load(open(f"{work}/{c}-{s}.json"))
        v = json.load(open(f"{work}/{c}-{s}.verify"))
        name = f"{c} ({arms} arms)" if s == 1 else c
        print(f"| {name} | {s} | {r['makespan']:.3f} s | {'valid' if v.get('valid') else 'INVALID'} | "
              f"{r.get('timing', '-')} | {r['lower_bound']:.3f} s ({r.get('lower_bound_method', '-')}) | "
              f"{100 * r['gap']:.2f} % | {r['search']['timings']:,} | {r['seconds_to_best']:.1f} s |".replace(",", " "))
PY
