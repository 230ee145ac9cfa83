#!/usr/bin/env python3
"""Re-checks the TSPLIB bound runs of a sweep folder without any of duet's code.

For every bound record on a TSPLIB instance: the tours are re-evaluated from the sweep's copy
of the file in 50-digit decimal arithmetic (exact Euclidean lengths, node 1 the depot) and
must give the record's upper bound, serve every city once and use at most the fleet. Where
the record says "optimal" because the round trip bound met the tours (lower_method
round_trip), the claim is proven here independently: the farthest city's round trip,
2 max_i d(1, i), is a lower bound on any plan (the tour through that city is a closed walk
through it), so tours of that makespan are optimal. Other optimality proofs (branch and cut)
are listed as not re-checked.

Usage: scripts/check_mtsplib.py SWEEP_DIR   (exit 1 on any mismatch)
"""
import decimal
import json
import pathlib
import sys

decimal.getcontext().prec = 50
D = decimal.Decimal


def read_tsplib(path):
    coords, reading, euclidean = [], False, False
    for line in pathlib.Path(path).read_text().splitlines():
        line = line.strip()
        if line.replace(" ", "").startswith("EDGE_WEIGHT_TYPE:"):
            euclidean = line.split(":", 1)[1].strip() == "EUC_2D"
        if line.startswith("NODE_COORD_SECTION"):
            reading = True
            continue
        if line == "EOF":
            break
        if reading and line:
            _, x, y = line.split()[:3]
            coords.append((D(x), D(y)))
    if not euclidean:
        raise SystemExit(f"{path}: not an EUC_2D file (the only kind this check reads)")
    return coords


def dist(a, b):
    return ((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2).sqrt()


def main(folder):
    folder = pathlib.Path(folder)
    failures, rows = 0, []
    for record_path in sorted((folder / "records").glob("*.json")):
        r = json.loads(record_path.read_text())
        inst = r["instance"]
        if r.get("status") == "error" or not inst["file"].endswith(".tsp"):
            continue
        if "tours" not in r:
            failures += 1
            rows.append((r["job"], "-", "-", "-", "MISSING TOURS"))
            continue
        coords = read_tsplib(folder / inst["file"])
        depot, cities = coords[0], coords[1:]
        tours = r["tours"]
        served = sorted(t for tour in tours for t in tour)
        ok = len(tours) <= inst["vehicles"] and served == list(range(len(cities)))
        lengths = []
        for tour in tours:
            if not tour:
                lengths.append(D(0))
                continue
            path = [depot] + [cities[t] for t in tour] + [depot]
            lengths.append(sum(dist(path[i], path[i + 1]) for i in range(len(path) - 1)))
        makespan = max(lengths)
        ok = ok and abs(float(makespan) - r["upper_bound"]) <= 1e-9 * max(1.0, r["upper_bound"])
        round_trip = 2 * max(dist(depot, c) for c in cities)
        proof = "-"
        if r["status"] == "optimal":
            if r["counters"]["lower_method"] == "round_trip":
                # duet says "optimal" at a gap of 1e-5; only an exact meeting is a proof here.
                proven = makespan <= round_trip * (1 + D("1e-30"))
                proof = "round trip: re-checked" if proven else "round trip: within 1e-5 only, not re-checked"
            else:
                proof = r["counters"]["lower_method"] + ": not re-checked"
        failures += not ok
        rows.append((r["job"], f"{makespan:.6f}", f"{round_trip:.6f}", proof, "ok" if ok else "MISMATCH"))
    print("| job | makespan (50 digits, rounded) | farthest round trip | optimality | tours |")
    print("| --- | --- | --- | --- | --- |")
    for row in rows:
        print("| " + " | ".join(row) + " |")
    return 1 if failures else 0


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1]))
