#!/usr/bin/env bash
# duet layout, NLopt + Ipopt against the grid baseline with the same evaluation budget, on
# paper102 and random 50- and 200-task cells with and without restricted tasks (30 %).
# One row per run: today's and the written cell's verified makespan and proven bound, the
# reduction, the proxy before and after, and the wall time.
# Usage: scripts/bench_layout.sh [solve seconds (60)] [evaluations (600)] [seeds... (1)]
set -euo pipefail
duet=${DUET:-./build/app/duet}
solve_time=${1:-60}
evaluations=${2:-600}
shift 2 || true
seeds=("${@:-1}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
instances=(instances/paper102.json)
for spec in "50 0" "50 0.3" "200 0" "200 0.3"; do
  set -- $spec
  f=$tmp/random$1-r$2.json
  "$duet" generate random --tasks "$1" --seed 1 --restricted "$2" --out "$f" 2>/dev/null
  instances+=("$f")
done
echo "| cell | seed | method | today: makespan (LB) | new: makespan (LB, gap) | reduction | proxy today -> new | evaluations (feasible) | wall |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- |"
for inst in "${instances[@]}"; do
  for seed in "${seeds[@]}"; do
    for method in nlopt grid; do
      start=$(date +%s.%N)
      "$duet" layout "$inst" --method "$method" --seed "$seed" --solve-time "$solve_time" \
        --evaluations "$evaluations" --out "$tmp/cell.json" --json --quiet >"$tmp/r.json"
      end=$(date +%s.%N)
      python3 - "$tmp/r.json" "$inst" "$seed" "$method" "$start" "$end" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); name = sys.argv[2].split('/')[-1].removesuffix('.json')
t, n = j["today"], j["new"]
w = n if j["written"] == "new" else t
def lb(c): return f"{c['lower_bound']:.3f}" if c.get("lower_bound") is not None else "-"
gap = f"{100 * w['gap']:.2f} %" if w.get("gap") is not None else "-"
red = 100 * (1 - w["makespan"] / t["makespan"])
print(f"| {name} | {sys.argv[3]} | {sys.argv[4]} | {t['makespan']:.3f} ({lb(t)}) | "
      f"{w['makespan']:.3f} ({lb(w)}, {gap}) | {red:.2f} % | {t['proxy']:.3f} -> {n['proxy']:.3f} | "
      f"{j['global']['evaluations']} ({j['global']['feasible']}) | {float(sys.argv[6]) - float(sys.argv[5]):.0f} s |")
PY
    done
  done
done
