#!/usr/bin/env python3
"""Tests of mtsp_glpk (CTest `recheck`), against an enumeration written here.

1. Random tiny instances (5-7 customers, 2 or 3 vehicles): the optimum by enumerating every
   assignment of customers to vehicles and every order, in Python. mtsp_glpk must prove the
   optimum, refute a claim 1 % above it with tours that this script re-evaluates (every
   customer once, at most M tours, makespan below the claim), and refute the optimum plus
   2e-5 with the optimum itself.
2. eil51 with 2 vehicles (TSPLIB; proven optimal in the literature at 222.73): the claim
   222.7333 is proven, 222.76 is refuted.
3. Bad input: one line on stderr, exit 3.

Usage: test_mtsp_glpk.py MTSP_GLPK SOURCE_DIR
"""
import itertools
import json
import math
import random
import subprocess
import sys
import tempfile

tool, source = sys.argv[1], sys.argv[2]
failures = []


def run(*args):
    p = subprocess.run([tool, *map(str, args)], capture_output=True, text=True)
    return p.returncode, (json.loads(p.stdout) if p.stdout.strip() else None), p.stderr


def tour_length(pts, tour):
    path = [pts[0]] + [pts[c] for c in tour] + [pts[0]]
    return sum(math.dist(path[i], path[i + 1]) for i in range(len(path) - 1))


def optimum(pts, m):
    """Min-max over every split of customers 1..n into m (possibly empty) groups, each group
    toured in its best order."""
    n = len(pts) - 1
    best_tour = {}

    def group_cost(group):
        if group not in best_tour:
            best_tour[group] = min(
                (tour_length(pts, order) for order in itertools.permutations(group)), default=0.0)
        return best_tour[group]

    best = math.inf
    for labels in itertools.product(range(m), repeat=n):
        groups = [tuple(c + 1 for c in range(n) if labels[c] == k) for k in range(m)]
        best = min(best, max(group_cost(g) for g in groups))
    return best


def check_tours(pts, m, out, claim, name):
    tours = out.get("tours", [])
    served = sorted(c for t in tours for c in t)
    # mtsp_glpk numbers nodes as the file does: 1 is the depot, customers 2..n+1.
    if served != list(range(2, len(pts) + 1)) or len(tours) > m:
        failures.append(f"{name}: refuting tours do not serve every customer once: {tours}")
        return None
    makespan = max(tour_length(pts, [c - 1 for c in t]) for t in tours)
    if makespan > claim * (1 - 1e-5) + 1e-9:
        failures.append(f"{name}: refuting tours have makespan {makespan} above the claim")
    return makespan


def write_tsp(path, pts):
    with open(path, "w") as f:
        f.write(f"NAME : t\nTYPE : TSP\nDIMENSION : {len(pts)}\nEDGE_WEIGHT_TYPE : EUC_2D\n")
        f.write("NODE_COORD_SECTION\n")
        for i, (x, y) in enumerate(pts):
            f.write(f"{i + 1} {x} {y}\n")
        f.write("EOF\n")


rng = random.Random(2026)
with tempfile.TemporaryDirectory() as tmp:
    for t in range(12):
        n, m = rng.randint(5, 7), rng.choice([2, 3])
        pts = [(rng.randint(0, 100), rng.randint(0, 100)) for _ in range(n + 1)]
        if t % 3 == 1:
            pts[0] = (50, 50)  # a central depot
        path = f"{tmp}/t{t}.tsp"
        write_tsp(path, pts)
        opt = optimum(pts, m)
        name = f"tiny {t} (n={n}, m={m}, optimum {opt:.6f})"
        rc, out, err = run(path, m, repr(opt))
        if rc != 0 or out["result"] != "proven":
            failures.append(f"{name}: the optimum not proven: {out} {err}")
        rc, out, err = run(path, m, repr(opt * 1.01))
        if rc != 1 or out["result"] != "refuted":
            failures.append(f"{name}: 1 % above the optimum not refuted: {out} {err}")
        else:
            check_tours(pts, m, out, opt * 1.01, name)
        rc, out, err = run(path, m, repr(opt * (1 + 2e-5)))
        if rc != 1 or out["result"] != "refuted":
            failures.append(f"{name}: 2e-5 above the optimum not refuted: {out} {err}")
        else:
            ms = check_tours(pts, m, out, opt * (1 + 2e-5), name)
            if ms is not None and abs(ms - opt) > 1e-9 * opt:
                failures.append(f"{name}: refuted by {ms}, not by the optimum")

    eil51 = f"{source}/instances/tsplib/eil51.tsp"
    rc, out, err = run(eil51, 2, "222.7333", "--time-limit", 300)
    if rc != 0 or out["result"] != "proven":
        failures.append(f"eil51 m=2: 222.7333 not proven: {out} {err}")
    rc, out, err = run(eil51, 2, "222.76", "--time-limit", 300)
    if rc != 1 or out["result"] != "refuted" or not out["makespan"] < 222.76:
        failures.append(f"eil51 m=2: 222.76 not refuted: {out} {err}")

    write_tsp(f"{tmp}/bad.tsp", [(0, 0), (1, 1)])
    with open(f"{tmp}/geo.tsp", "w") as f:
        f.write("NAME : g\nDIMENSION : 2\nEDGE_WEIGHT_TYPE : GEO\nNODE_COORD_SECTION\n1 0 0\n2 1 1\nEOF\n")
    for args in ([f"{tmp}/missing.tsp", 2, "10"], [f"{tmp}/bad.tsp", 0, "10"],
                 [f"{tmp}/bad.tsp", 2, "-1"], [f"{tmp}/bad.tsp", 2, "nan"], [f"{tmp}/geo.tsp", 2, "10"]):
        rc, out, err = run(*args)
        if rc != 3 or len(err.strip().splitlines()) != 1:
            failures.append(f"bad input {args}: exit {rc}, stderr {err!r}")

for f in failures:
    print("FAIL:", f)
print("mtsp_glpk:", "all checks passed" if not failures else f"{len(failures)} failures")
sys.exit(1 if failures else 0)
