#!/usr/bin/env bash
# papers/reproduction.md's side-by-side table: one run of `duet reproduce instances/paper102.json`
# (seed 1, its defaults: about 100 s), its summary rows beside the seed paper's reported values
# (Chung and Hwang 2020, Tables 3 and 4 and the text; constants below, they are the paper's, not
# measured here). Prints the Markdown table.
# Usage: scripts/tables/reproduce.sh
source "$(dirname "$0")/common.sh"
"$duet" reproduce instances/paper102.json --out-dir "$work/out" >/dev/null
python3 - "$work/out/reproduce.md" <<'PY'
import sys
# duet's summary rows, by the start of their label (solvers/pipeline/reproduce.cpp), and the
# seed paper's value for the same quantity ("-": the paper has none).
PAPER = [
    ("plans (distinct, feasible)", "80"),
    ("best synchronized GA plan", "24.081 s"),
    ("heuristic on it (GA rank 1)", "22.733 s (-5.6 %)"),
    ("best heuristic result", "22.570 s, from GA rank 22; -6.3 % vs the best GA plan"),
    ("its desynchronized steps", "27 of 51"),
    ("heuristic reductions over all plans", "0.651 to 1.887 s"),
    ("plans meeting the exceptional case (8)", "2 of 80"),
    ("best exact timing of the same plans", "- (not in the paper)"),
    ("memetic search on the exact makespan", "- (not in the paper)"),
    ('"ideal"', "21.06 s (-12.5 %), a heuristic value taken from Yoon 2019"),
    ("the relaxation's tours", "- (not in the paper)"),
    ("proven lower bound of the relaxation", "none"),
]
rows = {}
for line in open(sys.argv[1], encoding="utf-8"):
    cells = [c.strip() for c in line.strip().strip("|").split("|")]
    if len(cells) == 2 and cells[0] not in ("quantity", "---"):
        rows[cells[0]] = cells[1]
print("| quantity (duet's label) | seed paper (their cell) | duet (paper102, seed 1) |")
print("| --- | --- | --- |")
for prefix, paper in PAPER:
    hits = [k for k in rows if k.startswith(prefix)]
    if len(hits) != 1:
        sys.exit(f"reproduce.sh: no single row '{prefix}' in reproduce.md (found {len(hits)})")
    print(f"| {hits[0]} | {paper} | {rows[hits[0]]} |")
PY
