#!/usr/bin/env bash
# The README's main job as a fresh clone runs it: `duet solve instances/paper102.json` with its
# defaults (memetic, 60 s) for seeds 1-5, one run at a time, from a cold relation cache (the
# first run builds it, as in a fresh clone), each plan checked by `duet verify`; then
# `duet bound` with 120 s for the relaxation's own proof. Prints the README's Markdown table.
# Usage: scripts/tables/main_job.sh [SEEDS]   (default "1 2 3 4 5"; about 7 minutes)
source "$(dirname "$0")/common.sh"
seeds=${1:-1 2 3 4 5}
export DUET_CACHE_DIR=$work/cache
for s in $seeds; do
  "$duet" solve instances/paper102.json --seed "$s" --quiet --json --out "$work/s$s.json" >"$work/s$s.sum"
  "$duet" verify instances/paper102.json "$work/s$s.json" --json >"$work/s$s.verify"
done
"$duet" bound instances/paper102.json --time-limit 120 --json >"$work/bound.json"
python3 - "$work" $seeds <<'PY'
import json, sys
work, seeds = sys.argv[1], sys.argv[2:]
bound = json.load(open(f"{work}/bound.json"))
relax = bound["lower_bound"]
proof = "proven optimal" if bound["status"] == "optimal" else f"lower bound, {bound['status']}"
print("| seed | makespan | `duet verify` | bound within the run (method) | gap | above the "
      f"relaxation's {relax:.3f} s ({proof}, `duet bound`, 120 s) | best plan found at | exact timings |")
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
for s in seeds:
    r = json.load(open(f"{work}/s{s}.sum"))
    v = json.load(open(f"{work}/s{s}.verify"))
    ok = "valid" if v.get("valid") else "INVALID"
    ms, lb = r["makespan"], r["lower_bound"]
    print(f"| {s} | {ms:.4f} s | {ok} | {lb:.4f} s ({r.get('lower_bound_method', '-')}) | "
          f"{100 * r['gap']:.2f} % | {100 * (ms - relax) / relax:.3f} % | {r['seconds_to_best']:.1f} s | "
          f"{r['search']['timings']:,} |".replace(",", " "))
PY
