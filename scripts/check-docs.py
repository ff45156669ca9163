#!/usr/bin/env python3
"""The docs cannot drift: every relative link of the Markdown files resolves, and every
`make TARGET` they name is a target of the Makefile.

  check-docs.py [ROOT]

ROOT (default: the repository) is searched for README.md and docs/**/*.md and lib/*/README.md.
A link's #anchor is checked against the headings of the file it points to (GitHub's rule:
lower case, punctuation dropped, spaces to hyphens). Prints one line per broken link or
unknown target; exit 0 when there is none, 1 otherwise, 2 on bad arguments.
"""
import glob
import os
import re
import subprocess
import sys

LINK = re.compile(r"\]\(([^)\s]+)\)")
MAKE = re.compile(r"`make ([a-z][a-z0-9-]*)(?=[`\s])")


def anchors(path):
    out = set()
    with open(path, encoding="utf-8") as f:
        for line in f:
            m = re.match(r"#+\s+(.*)", line)
            if m:
                text = re.sub(r"[^\w\- ]", "", m.group(1).strip().lower())
                out.add(text.replace(" ", "-"))
    return out


def make_targets(root):
    text = subprocess.run(["make", "-pRrq", "-C", root, "-f", "Makefile", ":"], capture_output=True, text=True).stdout
    return {m.group(1) for m in re.finditer(r"^([A-Za-z0-9][A-Za-z0-9_.-]*):", text, re.M)}


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), ".."))
    if not os.path.isfile(os.path.join(root, "README.md")):
        print(f"check-docs: error: no README.md in '{root}'", file=sys.stderr)
        print("hint: give the repository's root", file=sys.stderr)
        return 2
    files = [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "**", "*.md"), recursive=True))
    files += sorted(glob.glob(os.path.join(root, "lib", "*", "README.md")))
    targets = make_targets(root) if os.path.isfile(os.path.join(root, "Makefile")) else set()
    problems = []
    for path in files:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        where = os.path.relpath(path, root)
        for m in LINK.finditer(text):
            link = m.group(1)
            if re.match(r"[a-z]+:", link):  # a URL
                continue
            target, _, anchor = link.partition("#")
            full = os.path.normpath(os.path.join(os.path.dirname(path), target)) if target else path
            if not os.path.exists(full):
                problems.append(f"{where}: link '{link}': no such file")
            elif anchor and full.endswith(".md") and anchor not in anchors(full):
                problems.append(f"{where}: link '{link}': no heading '#{anchor}' in {os.path.relpath(full, root)}")
        if targets:
            for m in MAKE.finditer(text):
                if m.group(1) not in targets:
                    problems.append(f"{where}: `make {m.group(1)}` is not a target of the Makefile")
    for p in problems:
        print(p)
    print(f"check-docs: {len(files)} files, {len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
