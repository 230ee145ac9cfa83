#!/usr/bin/env bash
# Methods side by side across cell sizes: the synchronized GA, the seed's heuristic, exact
# timing of the GA plans, the relaxation's tours timed exactly, and the memetic search, with
# the memetic's gap to the proven lower bound of the relaxation (the LP it computes itself).
# Usage: scripts/bench_search.sh [seconds per relaxation and memetic run] [seeds...]
set -euo pipefail
duet=${DUET:-./build/app/duet}
limit=${1:-60}
shift || true
seeds=("${@:-1}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export DUET_CACHE_DIR=$tmp/cache
echo "| instance | seed | sync-ga | paper | exact (GA plans) | relaxation tours | memetic | LB | memetic gap | time to within 1 % of final |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |"
instances=(instances/paper102.json)
for spec in "50 0" "50 0.3" "200 0" "200 0.3" "500 0" "500 0.3"; do
  set -- $spec
  f=$tmp/random$1-r$2.json
  "$duet" generate random --tasks "$1" --seed 1 --restricted "$2" --out "$f" 2>/dev/null
  instances+=("$f")
done
for inst in "${instances[@]}"; do
  for seed in "${seeds[@]}"; do
    common=(--seed "$seed" --generations 30 --quiet --json)
    s=$("$duet" solve "$inst" --method sync-ga "${common[@]}" | python3 -c "import json,sys; print(json.load(sys.stdin)['makespan'])")
    p=$("$duet" solve "$inst" --method paper "${common[@]}" | python3 -c "import json,sys; print(json.load(sys.stdin)['makespan'])")
    e=$("$duet" solve "$inst" --method exact "${common[@]}" | python3 -c "import json,sys; print(json.load(sys.stdin)['makespan'])")
    r=$("$duet" solve "$inst" --method relaxation "${common[@]}" --time-limit "$limit" | python3 -c "import json,sys; print(json.load(sys.stdin)['makespan'])")
    "$duet" solve "$inst" --method memetic "${common[@]}" --time-limit "$limit" > "$tmp/m.json"
    python3 - "$tmp/m.json" "$inst" "$seed" "$s" "$p" "$e" "$r" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); name = sys.argv[2].split('/')[-1].removesuffix('.json')
m, lb = j["makespan"], j["lower_bound"]
hist = j.get("history", [])
t1 = next((t for t, v in hist if v <= m * 1.01), 0.0)
print(f"| {name} | {sys.argv[3]} | {float(sys.argv[4]):.3f} | {float(sys.argv[5]):.3f} | {float(sys.argv[6]):.3f} | "
      f"{float(sys.argv[7]):.3f} | {m:.3f} | {lb:.3f} | {100*(m-lb)/lb:.2f} % | {t1:.1f} s |")
PY
  done
done
