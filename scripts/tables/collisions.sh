#!/usr/bin/env bash
# The README's "Bounds where collisions matter" tables. Crossing cells: `duet solve` (the memetic
# search, 300 s) and `duet bound --collisions` (300 s) side by side, one per core, the plan
# checked by `duet verify`. Tiny cells: `duet solve --method optimal` (60 s) for the optimum,
# `duet bound --collisions` (10 s) and the memetic search (10 s), each against the optimum.
# Usage: scripts/tables/collisions.sh [SECONDS]   (about 20 minutes with the default 300)
source "$(dirname "$0")/common.sh"
export DUET_CACHE_DIR=$work/cache
limit=${1:-300}
large=(cross60-s1 cross200-s1 line3-150-s1-x1.00)
tiny=(cross6-s1 cross8-s1 cross10-s1 random6-s1 random8-s1 random10-s1)
for c in "${large[@]}"; do "$duet" info "instances/$c.json" --json >"$work/$c.info"; done
for c in "${large[@]}"; do
  "$duet" solve "instances/$c.json" --time-limit "$limit" --quiet --json \
    --out "$work/$c.plan" >"$work/$c.solve" &
  "$duet" bound "instances/$c.json" --time-limit "$limit" --collisions --json >"$work/$c.bound" &
  wait
  "$duet" verify "instances/$c.json" "$work/$c.plan" --json >"$work/$c.verify"
done
for c in "${tiny[@]}"; do
  f=instances/tiny/$c.json
  "$duet" solve "$f" --method optimal --time-limit 60 --quiet --json --out "$work/$c.plan" \
    >"$work/$c.optimal" &
  "$duet" solve "$f" --time-limit 10 --quiet --json >"$work/$c.memetic" &
  wait
  "$duet" bound "$f" --time-limit 10 --collisions --json >"$work/$c.bound"
  "$duet" verify "$f" "$work/$c.plan" --json >"$work/$c.verify"
done
python3 - "$work" "$limit" "${large[*]}" "${tiny[*]}" <<'PY'
import json, sys
work, limit, large, tiny = sys.argv[1], sys.argv[2], sys.argv[3].split(), sys.argv[4].split()
def load(name):
    return json.load(open(f"{work}/{name}"))
print(f"| cell | arms, tasks | best plan ({limit} s, `duet verify`) | collision-free bound "
      f"| counting collisions ({limit} s) | gap (plan - bound) / plan |")
print("| --- | --- | --- | --- | --- | --- |")
for c in large:
    s, b, v, info = load(f"{c}.solve"), load(f"{c}.bound"), load(f"{c}.verify"), load(f"{c}.info")
    best = max(b["lower_bound"], b["collision"]["lower_bound"])
    gap = (s["makespan"] - best) / s["makespan"]
    print(f"| {c} | {info['arms']}, {info['tasks']} | {s['makespan']:.3f} s "
          f"({'valid' if v.get('valid') else 'INVALID'}) | {b['lower_bound']:.3f} s "
          f"({b['method']}) | {b['collision']['lower_bound']:.3f} s ({b['collision']['method']}, "
          f"{b['collision']['clique_cuts']} clique cuts) | {100 * gap:.1f} % |")
print()
print("| tiny cell | optimum (`--method optimal`, 60 s) | plan search | collision-free bound / "
      "optimum | counting collisions / optimum | memetic 10 s / optimum |")
print("| --- | --- | --- | --- | --- | --- |")
for c in tiny:
    o, m, b, v = load(f"{c}.optimal"), load(f"{c}.memetic"), load(f"{c}.bound"), load(f"{c}.verify")
    opt = o["makespan"]
    proven = o["status"] == "optimal" and v.get("valid")
    print(f"| {c} | {opt:.4f} s ({o['status']}{'' if v.get('valid') else ', INVALID'}) | "
          f"{o['phases'].get('plan_search', 0):.2f} s | {b['lower_bound'] / opt:.3f} | "
          f"{b['collision']['lower_bound'] / opt:.3f} | {m['makespan'] / opt:.4f} |")
PY
