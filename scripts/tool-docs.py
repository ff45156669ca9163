#!/usr/bin/env python3
"""Each tool's docs page carries its options table, generated from the tool's own --help so that
the two cannot drift.

  tool-docs.py BIN_DIR DOCS_TOOLS_DIR [--check]

For every csi-* program in BIN_DIR (and the onnx-drive example) the page
DOCS_TOOLS_DIR/TOOL.md must hold the block between `<!-- options -->` and `<!-- /options -->`
rendered from `TOOL --help`. Without --check the blocks are rewritten in place (the prose around
them is the page's own); with --check nothing is written and every missing page, missing block
or stale table is one line. Exit 0 when all agree, 1 otherwise, 2 on bad arguments.
"""
import os
import re
import subprocess
import sys

BEGIN, END = "<!-- options -->", "<!-- /options -->"
SECTION = re.compile(r"^(Positionals|Options|Subcommands):\s*$")
ENTRY = re.compile(r"^  (\S.*?)(?:\s{2,}(\S.*))?$")
CONTINUED = re.compile(r"^\s{4,}(\S.*)$")


def help_text(program):
    run = subprocess.run([program, "--help"], capture_output=True, text=True, timeout=60)
    if run.returncode != 0 or not run.stdout.strip():
        raise SystemExit(f"tool-docs: error: '{program} --help' exited {run.returncode} with no help\nhint: build the tool again (make build)")
    return run.stdout


def parse(text):
    """(description, usage, [(section, names, value, what)]) of a CLI11 help text."""
    lines = text.splitlines()
    description, usage, rows, section = "", "", [], None
    for line in lines:
        if not line.strip():
            continue
        if line.startswith("Usage: "):
            usage = line[len("Usage: "):]
            continue
        m = SECTION.match(line)
        if m:
            section = m.group(1)
            continue
        if section is None:
            if not description:
                description = line.strip()
            continue
        m = ENTRY.match(line)
        if m and not line.startswith("    "):
            names, *value = m.group(1).split(" ", 1)
            rows.append([section, names, value[0].strip() if value else "", m.group(2) or ""])
            continue
        m = CONTINUED.match(line)
        if m and rows:
            rows[-1][3] = (rows[-1][3] + " " + m.group(1)).strip()
    return description, usage, rows


def cell(text):
    return text.replace("|", "\\|")


def render(tool, text):
    description, usage, rows = parse(text)
    out = [BEGIN, f"<!-- generated from `{tool} --help` by scripts/tool-docs.py: change the tool, then rerun it -->", ""]
    if description:
        out += [description, ""]
    out += [f"Usage: `{usage}`", ""]
    if rows:
        out += ["| option | value | what it does |", "|---|---|---|"]
        for section, names, value, what in rows:
            shown = names if section != "Positionals" else f"{names} (positional)"
            out.append(f"| `{cell(shown)}` | {'`' + cell(value) + '`' if value else ''} | {cell(what)} |")
        out.append("")
    out.append(END)
    return "\n".join(out)


def tools(bin_dir):
    names = sorted(n for n in os.listdir(bin_dir) if n.startswith("csi-") or n == "onnx-drive")
    return [n for n in names if os.access(os.path.join(bin_dir, n), os.X_OK)]


def main():
    args = [a for a in sys.argv[1:] if a != "--check"]
    check = "--check" in sys.argv[1:]
    if len(args) != 2 or not os.path.isdir(args[0]) or not os.path.isdir(args[1]):
        print(f"tool-docs: error: expected BIN_DIR DOCS_TOOLS_DIR, got {args}", file=sys.stderr)
        print("hint: tool-docs.py build/bin docs/tools [--check]", file=sys.stderr)
        return 2
    bin_dir, docs_dir = args
    found = tools(bin_dir)
    if not found:
        print(f"tool-docs: error: no csi-* program in '{bin_dir}'", file=sys.stderr)
        print("hint: build first (make build)", file=sys.stderr)
        return 2
    problems = []
    for tool in found:
        page = os.path.join(docs_dir, tool + ".md")
        block = render(tool, help_text(os.path.join(bin_dir, tool)))
        if not os.path.isfile(page):
            problems.append(f"{page}: no page for {tool}")
            continue
        with open(page, encoding="utf-8") as f:
            text = f.read()
        start, stop = text.find(BEGIN), text.find(END)
        if start < 0 or stop < start:
            problems.append(f"{page}: no '{BEGIN}' ... '{END}' block")
            continue
        current = text[start:stop + len(END)]
        if current == block:
            continue
        if check:
            old, new = current.splitlines(), block.splitlines()
            first = next((i for i, (a, b) in enumerate(zip(old, new)) if a != b), min(len(old), len(new)))
            shown = new[first] if first < len(new) else "(end of table)"
            problems.append(f"{page}: options table differs from `{tool} --help` at its line {first + 1}: want {shown!r}")
        else:
            with open(page + ".tmp", "w", encoding="utf-8") as f:
                f.write(text[:start] + block + text[stop + len(END):])
            os.replace(page + ".tmp", page)
    for problem in problems:
        print(problem)
    if problems and check:
        print("hint: python3 scripts/tool-docs.py build/bin docs/tools rewrites the tables", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
