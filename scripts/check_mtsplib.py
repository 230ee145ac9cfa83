#!/usr/bin/env python3
"""Re-checks the TSPLIB bound runs of a sweep folder without any of duet's code.

For every bound record on a TSPLIB instance: the tours are re-evaluated from the sweep's copy
of the file in 50-digit decimal arithmetic (exact Euclidean lengths, node 1 the depot) and
must give the record's upper bound, serve every city once and use at most the fleet. Where
the record says "optimal" because the round trip bound met the tours (lower_method
round_trip), the claim is proven here independently: the farthest city's round trip,
2 max_i d(1, i), is a lower bound on any plan (the tour through that city is a closed walk
through it), so tours of that makespan are optimal. Other optimality proofs (branch and cut)
are listed as not re-checked, unless --glpk names the independent GLPK re-check
(scripts/recheck/mtsp_glpk, also written without duet's code): then each such claim is
handed to it with the tours' makespan, and it must prove that no plan is shorter than
makespan (1 - 1e-5), duet's own tolerance for "optimal".

Usage: scripts/check_mtsplib.py SWEEP_DIR [--glpk MTSP_GLPK [--glpk-time S]]
  (exit 1 on any mismatch or a claim GLPK does not prove)
"""
import argparse
import decimal
import json
import pathlib
import subprocess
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


def glpk_recheck(tool, tsp, vehicles, makespan, seconds):
    """mtsp_glpk's verdict on 'no plan below makespan (1 - 1e-5)', and its JSON line."""
    claim = f"{makespan:.12f}"
    p = subprocess.run([tool, str(tsp), str(vehicles), claim, "--time-limit", str(seconds)],
                       capture_output=True, text=True)
    try:
        out = json.loads(p.stdout)
    except json.JSONDecodeError:
        return False, f"mtsp_glpk failed ({p.returncode}): {p.stderr.strip()[:200]}"
    proven = p.returncode == 0 and out.get("result") == "proven"
    verdict = f"{out.get('result')} in {out.get('seconds', 0):.1f} s, {out.get('nodes')} nodes"
    if out.get("result") == "refuted":
        verdict += f", REFUTED by a plan of makespan {out.get('makespan')}"
    return proven, verdict


def main(folder, glpk=None, glpk_time=1200):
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
            elif glpk:
                proven, verdict = glpk_recheck(glpk, folder / inst["file"], inst["vehicles"],
                                               makespan, glpk_time)
                proof = r["counters"]["lower_method"] + ": GLPK " + verdict
                if not proven:
                    proof += " NOT RE-CHECKED"
                    failures += 1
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
    parser = argparse.ArgumentParser(usage=__doc__)
    parser.add_argument("folder")
    parser.add_argument("--glpk", help="the mtsp_glpk binary: re-check branch-and-cut optima")
    parser.add_argument("--glpk-time", type=float, default=1200, help="seconds per re-check")
    args = parser.parse_args()
    sys.exit(main(args.folder, args.glpk, args.glpk_time))
