#!/usr/bin/env bash
# The README's table of the memetic search's exact timings at 1 000 tasks: `duet bench-timing
# --search-plan` (1 000 local-search moves drawn as the search draws them, timed with a cutoff
# 1 % above the plan's makespan; the first 20 also timed from scratch and compared) on two plans
# of `duet generate random --tasks 1000 --seed 1`, both fixed by their flags (no time limit):
#   start: the relaxation's best tours, timed (a start plan: the tours wait where they cross);
#   searched: the memetic search's plan after 2 children (a plan of the search's later phase).
# With DUET_OLD=BINARY the same rows follow for that binary, each plan timed by both binaries
# at once (one core each), so that their ratio holds on a shared machine.
# Usage: scripts/tables/search_timing.sh   (about 4 minutes)
source "$(dirname "$0")/common.sh"
export DUET_CACHE_DIR=$work/cache
cell=$work/random1000-s1.json
"$duet" generate random --tasks 1000 --seed 1 --out "$cell" >/dev/null 2>&1
"$duet" solve "$cell" --method relaxation --relaxation-runs 1 --relaxation-iterations 300 \
  --quiet --out "$work/start.plan" >/dev/null
"$duet" solve "$cell" --children 2 --generations 1 --relaxation-runs 1 \
  --relaxation-iterations 300 --bound-time 5 --quiet --out "$work/searched.plan" >/dev/null
bench() {  # binary plan
  "$1" bench-timing --quiet --instance "$cell" --search-plan "$work/$2.plan" --problems 1000 |
    tail -n 1
}
echo "| binary | plan | arms, tasks | makespan | timing the plan (ms) | building its problem (ms) | moves drawn | skipped by the busy bound | timed | within the cutoff | ms per timing (mean) | timings per second | fresh timings agreeing |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|---|"
for plan in start searched; do
  if [[ -n ${DUET_OLD:-} ]]; then
    bench "$DUET_OLD" "$plan" >"$work/old-$plan" &
  fi
  bench "$duet" "$plan" >"$work/new-$plan"
  wait
  echo "| this | $plan $(cat "$work/new-$plan")"
  if [[ -n ${DUET_OLD:-} ]]; then echo "| old | $plan $(cat "$work/old-$plan")"; fi
done
