#!/usr/bin/env bash
# papers/layout.md section 4's table: how many of each global stage's 600 proxy evaluations are
# feasible layouts (and how many layouts the reach check refused without an evaluation), from
# `duet layout CELL --global M --local none --solve-time 1 --seed 1 --json`: the NLopt methods
# with the default 200 proxy iterations (their paths follow the proxy's values), the baselines
# with 5 (which layouts they evaluate does not depend on them). Counts, not times: the same on
# any machine and load. Prints the table's Markdown.
# Usage: scripts/tables/layout_feasible.sh   (about 10 minutes on one core)
source "$(dirname "$0")/common.sh"
export DUET_CACHE_DIR=$work/cache
cells=(paper102 random200-s1 random200-s1-r0.30 random50-s1 random50-s1-r0.30)
cp instances/paper102.json "$work/paper102.json"
for n in 200 50; do
  "$duet" generate random --tasks "$n" --seed 1 --out "$work/random$n-s1.json" >/dev/null
  "$duet" generate random --tasks "$n" --seed 1 --restricted 0.3 --out "$work/random$n-s1-r0.30.json" >/dev/null
done
run() {  # cell, global method, proxy iterations
  "$duet" layout "$work/$1.json" --global "$2" --local none --solve-time 1 --seed 1 \
    --proxy-iterations "$3" --out "$work/$1.$2.cell.json" --json --quiet >"$work/$1.$2.json"
}
for g in direct-l crs2 isres; do for c in paper102 random200-s1; do run "$c" "$g" 200; done; done
for c in paper102 random200-s1; do run "$c" grid 5; done
for g in reach-grid random; do for c in "${cells[@]}"; do run "$c" "$g" 5; done; done
python3 - "$work" "${cells[@]}" <<'PY'
import json, os, sys
work, cells = sys.argv[1], sys.argv[2:]
print("| global | " + " | ".join(cells) + " |")
print("| --- |" + " --- |" * len(cells))
for g in ("direct-l", "crs2", "isres", "grid", "reach-grid", "random"):
    row = []
    for c in cells:
        f = f"{work}/{c}.{g}.json"
        if not os.path.exists(f):
            row.append("")
            continue
        r = json.load(open(f))["global"]
        cell = f"{r['feasible']} of {r['evaluations']}"
        if g in ("reach-grid", "random"):
            cell += f" ({r['rejected']})"
        if g == "reach-grid" and r.get("grid_points"):
            cell += ", " + " x ".join(str(p) for p in r["grid_points"])
        row.append(cell)
    print(f"| `{g}` | " + " | ".join(row) + " |")
PY
