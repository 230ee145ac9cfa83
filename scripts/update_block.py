#!/usr/bin/env python3
"""Replaces a stamped table block of a document with a command's Markdown output.

Usage: scripts/update_block.py DOC NAME [--stamp-command TEXT] -- COMMAND [ARG...]

Runs COMMAND (stdout: the block's Markdown, stderr passed through), then rewrites DOC between
`<!-- table:NAME ... -->` and `<!-- /table:NAME -->` (created at the end of DOC when missing)
with a fresh stamp, commit = HEAD (short), date = today (UTC), command = --stamp-command or
COMMAND as given; any kept/stale flag goes (papers/formats.md, "Table stamps"). Refuses (exit 1)
when COMMAND fails or prints nothing; DOC is written only after COMMAND succeeded.
Sweep tables are not written here: `duet sweep report --update` writes and stamps those.
"""
import datetime
import os
import re
import shlex
import subprocess
import sys


def main(argv):
    if "--" not in argv or argv.index("--") < 2:
        print(__doc__.strip().split("\n")[2], file=sys.stderr)
        return 2
    cut = argv.index("--")
    head, command = argv[:cut], argv[cut + 1:]
    doc, name = head[0], head[1]
    stamp_command = " ".join(shlex.quote(a) for a in command)
    if len(head) == 4 and head[2] == "--stamp-command":
        stamp_command = head[3]
    elif len(head) != 2:
        print("update_block.py: usage: DOC NAME [--stamp-command TEXT] -- COMMAND...",
              file=sys.stderr)
        return 2
    if not command:
        print("update_block.py: no command", file=sys.stderr)
        return 2
    if '"' in stamp_command or "-->" in stamp_command:
        print(f'update_block.py: the stamp\'s command may not hold \'"\' or "-->": {stamp_command}',
              file=sys.stderr)
        return 2
    r = subprocess.run(command, stdout=subprocess.PIPE)
    if r.returncode != 0:
        print(f"update_block.py: {stamp_command}: exit {r.returncode}; {doc} not updated",
              file=sys.stderr)
        return 1
    body = r.stdout.decode("utf-8").strip("\n")
    if not body:
        print(f"update_block.py: {stamp_command} printed nothing; {doc} not updated",
              file=sys.stderr)
        return 1
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    commit = subprocess.run(["git", "-C", root, "rev-parse", "--short", "HEAD"], check=True,
                            capture_output=True, text=True).stdout.strip()
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d")
    stamp = f'<!-- table:{name} commit={commit} date={date} command="{stamp_command}" -->'
    with open(doc, encoding="utf-8") as f:
        text = f.read()
    pattern = re.compile(r"^<!--\s*table:" + re.escape(name) + r"\s.*?-->\n(.*?)^<!--\s*/table:"
                         + re.escape(name) + r"\s*-->$", re.M | re.S)
    block = stamp + "\n" + body + "\n<!-- /table:" + name + " -->"
    found = pattern.search(text)
    if found:
        text = text[:found.start()] + block + text[found.end():]
    else:
        text = text.rstrip("\n") + "\n\n" + block + "\n"
    tmp = doc + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, doc)
    print(f"update_block.py: {doc}: table {name} (commit {commit}, {date})", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
