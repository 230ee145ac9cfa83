#!/usr/bin/env python3
"""The folders' layering: every #include "..." of a library or app file names a folder that its
own folder may use (the table below, README "Layout"), so there is no upward include and no
cycle. A new folder is added to the table, or the check fails. Tests may include anything.

Usage: scripts/check_layers.py [--root DIR]; prints one line per violation, exits 1 if any.
"""
import argparse
import pathlib
import re
import sys

# Folder -> the folders it may include (besides itself), lowest first. Keep it a DAG: a folder
# may only name folders listed above it.
LAYERS = {
    "core": [],  # errors, status, termination, options, units, rng, files, hashing
    "model": ["core"],  # the cell, kinematics, conflicts, plans, the timed-event problems
    "solvers/common": ["core", "model"],  # CLP/CBC under termination conditions, crossover
    "solvers/timing": ["core", "model", "solvers/common"],
    "solvers/seed": ["core", "model", "solvers/common"],
    "solvers/bounds": ["core", "model", "solvers/common"],
    "solvers/search": ["core", "model", "solvers/common", "solvers/timing", "solvers/bounds"],
    # the exact solver of small cells (branch and bound over plans)
    "solvers/optimal": ["core", "model", "solvers/common", "solvers/timing", "solvers/bounds"],
    "solvers/pipeline": ["core", "model", "solvers/common", "solvers/timing", "solvers/seed",
                         "solvers/bounds", "solvers/search", "solvers/optimal"],
    "solvers/layout": ["core", "model", "solvers/common", "solvers/bounds", "solvers/pipeline"],
    "viz": ["core", "model"],  # SVG figures
    "bench": ["core", "model", "solvers/common", "solvers/timing", "solvers/seed",
              "solvers/bounds", "solvers/search", "solvers/optimal", "solvers/pipeline", "solvers/layout", "viz"],
    "app": ["core", "model", "solvers/common", "solvers/timing", "solvers/seed",
            "solvers/bounds", "solvers/search", "solvers/optimal", "solvers/pipeline", "solvers/layout", "viz",
            "bench"],
}
SOURCES = ("core", "model", "solvers", "viz", "bench", "app")


def folder_of(path: str) -> str:
    parts = path.split("/")
    return "/".join(parts[:2]) if parts[0] == "solvers" else parts[0]


def check_table() -> list[str]:
    problems = []
    order = list(LAYERS)
    for name, allowed in LAYERS.items():
        for dep in allowed:
            if dep not in LAYERS or order.index(dep) >= order.index(name):
                problems.append(f"check_layers.py: {name} may use {dep}, which is not listed above it")
    return problems


def check_tree(root: pathlib.Path) -> list[str]:
    problems = []
    for top in SOURCES:
        for path in sorted((root / top).rglob("*")):
            if path.suffix not in (".cpp", ".hpp"):
                continue
            rel = path.relative_to(root).as_posix()
            own = folder_of(rel)
            if own not in LAYERS:
                problems.append(f"{rel}: folder {own} is not in scripts/check_layers.py's table")
                continue
            for line_no, line in enumerate(path.read_text().splitlines(), 1):
                m = re.match(r'\s*#\s*include\s+"([^"]+)"', line)
                if not m:
                    continue
                target = folder_of(m.group(1))
                if target != own and target not in LAYERS[own]:
                    problems.append(f"{rel}:{line_no}: {own} includes {m.group(1)} ({target} is "
                                    f"not below {own})")
    return problems


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--root", default=pathlib.Path(__file__).resolve().parent.parent,
                        type=pathlib.Path)
    args = parser.parse_args()
    problems = check_table() + check_tree(args.root)
    for p in problems:
        print(p)
    files = sum(1 for top in SOURCES for p in (args.root / top).rglob("*")
                if p.suffix in (".cpp", ".hpp"))
    if files == 0:
        print(f"check_layers.py: no sources under {args.root}")
        return 1
    print(f"check_layers.py: {files} files, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
