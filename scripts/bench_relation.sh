#!/usr/bin/env bash
# Conflict-relation build time and memory: paper102 (cold and warm cache) and random cells
# of 100..3000 tasks (a row that takes over 120 s is cut and marked). Usage: scripts/bench_relation.sh [path/to/duet]
set -euo pipefail
duet=${1:-./build/app/duet}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export DUET_CACHE_DIR=$tmp/cache
row() {  # instance, extra flags
  local out
  if ! out=$( { /usr/bin/time -f "%e %M" timeout 120 "$duet" info "$1" --json "${@:2}" > "$tmp/info.json"; } 2>&1 | tail -1) || [[ ! -s $tmp/info.json ]]; then
    echo "| ${1##*/} | | | | | | over 120 s (cut) | |"
    return
  fi
  python3 - "$tmp/info.json" "$out" "$1" <<'PY'
import json, sys
j = json.load(open(sys.argv[1])); wall, kb = sys.argv[2].split()
r = j["relation"]
print(f"| {sys.argv[3].split('/')[-1]} | {j['tasks']} | {r['states']['A']} x {r['states']['B']} | {r['mode']} | "
      f"{r['cache']} | {r['build_seconds']:.3f} s | {float(wall):.2f} s | {int(kb)/1024:.1f} MB |")
PY
}
echo "| instance | tasks | states A x B | mode | cache | relation | info wall | peak memory |"
echo "| --- | --- | --- | --- | --- | --- | --- | --- |"
row instances/paper102.json
row instances/paper102.json
for n in 100 200 300 500 1000 3000; do
  "$duet" generate random --tasks "$n" --seed 1 --out "$tmp/random$n.json" 2>/dev/null
  row "$tmp/random$n.json" --no-cache
done
