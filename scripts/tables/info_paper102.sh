#!/usr/bin/env bash
# The README's "Measured" table: paper102's reach, its conflict relation built from a cold cache
# (two threads, then one), loaded from the cache, and its conflict densities (`duet info`).
# Prints the table's Markdown. Usage: scripts/tables/info_paper102.sh   (about 20 s)
source "$(dirname "$0")/common.sh"
p=instances/paper102.json
timed() {  # OUT, duet arguments: wall and CPU seconds of the whole command in OUT.time
  /usr/bin/time -f "%e %U %S" -o "$work/$1.time" "$duet" info "$p" --json --cache-dir "$work/cache" "${@:2}" >"$work/$1.json"
}
timed cold --no-cache
timed one --no-cache --threads 1
timed fill                 # writes the cache
timed warm                 # reads it
python3 - "$work" "$p" <<'PY'
import json, sys
work, p = sys.argv[1], sys.argv[2]
j = {k: json.load(open(f"{work}/{k}.json")) for k in ("cold", "one", "warm")}
t = {k: [float(x) for x in open(f"{work}/{k}.time").read().split()] for k in ("cold", "one", "warm")}
s = j["cold"]["served_by"]
rel = lambda k: j[k]["relation"]
print("| what | measured | command |")
print("| --- | --- | --- |")
print(f"| paper102 reach | A {s['A']}, B {s['B']}, both {s['both']} | `duet info {p}` |")
print(f"| paper102 relation, cold cache, 2 threads | {rel('cold')['build_seconds']:.2f} s "
      f"(whole command {t['cold'][0]:.2f} s) | `duet info {p} --no-cache` |")
print(f"| paper102 relation, one thread | {rel('one')['build_seconds']:.2f} s "
      f"(command CPU {t['one'][1] + t['one'][2]:.2f} s) | `... --no-cache --threads 1` |")
assert rel("warm")["cache"] != "off", rel("warm")["cache"]
print(f"| paper102 relation, from the cache ({rel('warm')['cache']}) | {rel('warm')['build_seconds']:.3f} s "
      f"(whole command {t['warm'][0]:.2f} s) | `duet info {p}` (second run) |")
c = j["cold"]["conflicts"]
d = ", ".join(f"{k} {100 * v['density']:.2f} %" for k, v in c.items())
print(f"| paper102 conflict densities | {d} | |")
PY
