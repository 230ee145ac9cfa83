#!/usr/bin/env bash
# Regenerates the measured tables of README.md and papers/*.md from papers/tables.json, at the
# current commit: every automated table, or the named ones, each command writing its block and
# stamp (sweep tables: scripts/sweep_table.sh, stamped by `duet sweep report --update`; others:
# scripts/update_block.py around the manifest's command, which prints the block's Markdown).
# Refuses while tracked files other than the documents have uncommitted changes (a stamp names
# the commit the binary was built at), builds first, lists the tables it cannot remake yet
# ("automated": false) and ends with scripts/check_docs.py. Commit the documents afterwards.
# Usage: scripts/regenerate_docs.sh [--list] [--dry-run] [TABLE...]
#   scripts/regenerate_docs.sh bounds          # one table (4 min)
#   scripts/regenerate_docs.sh                 # all of them (hours on 2 cores: see --list)
set -euo pipefail
cd "$(dirname "$0")/.."
manifest=papers/tables.json
list=0 dry=0
names=()
while (($#)); do
  case $1 in
    --list) list=1; shift ;;
    --dry-run) dry=1; shift ;;
    -*) echo "regenerate_docs.sh: unknown flag $1" >&2; exit 2 ;;
    *) names+=("$1"); shift ;;
  esac
done
# NAME<TAB>kind<TAB>doc<TAB>minutes<TAB>command, kind: auto | manual | history
rows=$(python3 - "$manifest" ${names[@]+"${names[@]}"} <<'PY'
import json, sys
tables = json.load(open(sys.argv[1]))["tables"]
want = sys.argv[2:]
for n in want:
    if n not in tables:
        sys.exit(f"regenerate_docs.sh: no table {n} in {sys.argv[1]}")
for n, t in tables.items():
    if want and n not in want:
        continue
    kind = "history" if t.get("history") else "auto" if t.get("automated") else "manual"
    print("\t".join([n, kind, t["doc"], str(t.get("minutes", "?")), t["command"]]))
PY
)
if ((list)); then
  printf '%s\n' "$rows" | awk -F'\t' '{printf "%-24s %-8s %-28s %4s min  %s\n", $1, $2, $3, $4, $5}'
  exit 0
fi
if ((!dry)); then
  dirty=$(git status --porcelain --untracked-files=no -- . ':(exclude)*.md' ':(exclude)papers/tables.json')
  if [[ -n $dirty ]]; then
    echo "regenerate_docs.sh: uncommitted changes to code; commit them first, so that the stamps are true:" >&2
    echo "$dirty" >&2
    exit 1
  fi
  # Configure again: the records' commit is read at configure time.
  cmake -S . -B build >/dev/null && cmake --build build -j2 >/dev/null
fi
manual=()
while IFS=$'\t' read -r name kind doc minutes command; do
  [[ -n $name ]] || continue
  case $kind in
    history) continue ;;
    manual) manual+=("$name: $command"); continue ;;
  esac
  echo "regenerate_docs.sh: $name ($doc, about $minutes min): $command" >&2
  ((dry)) && continue
  if [[ $command == scripts/sweep_table.sh* ]]; then
    bash -c "$command"
  else
    python3 scripts/update_block.py "$doc" "$name" --stamp-command "$command" -- bash -c "$command"
  fi
done <<<"$rows"
if ((${#manual[@]})); then
  echo "regenerate_docs.sh: not automated yet, measure by hand and stamp (papers/formats.md):" >&2
  printf '  %s\n' "${manual[@]}" >&2
fi
((dry)) || python3 scripts/check_docs.py
