#!/usr/bin/env bash
# The docs cannot drift (scripts/check-docs.py): every relative link of README.md, docs/ and
# lib/*/README.md resolves (anchors too) and every `make TARGET` they name exists; and the check
# itself fails on a broken link and an unknown target.
set -u
src=$1
source "$(dirname "$0")/common.sh" check-docs
check=$src/scripts/check-docs.py
/usr/bin/env python3 "$check" "$src" > "$tmp/out" 2>&1 || { cat "$tmp/out"; fail "the repository's docs have broken links or targets"; }
# Configs carry short tags, not logs: no YAML file under data/ has more comment lines than
# settings (keys, flow-mapping keys included); the history of a value goes to docs/notebook/.
/usr/bin/python3 - "$src/data" > "$tmp/configs" <<'PY' || { cat "$tmp/configs"; fail "a config file reads as a log"; }
import glob, re, sys
bad = 0
for path in sorted(glob.glob(sys.argv[1] + "/**/*.yaml", recursive=True)):
    lines = open(path, encoding="utf-8").read().split("\n")
    comments = sum(1 for l in lines if l.strip().startswith("#"))
    code = [l.split(" #")[0] for l in lines if not l.strip().startswith("#")]
    settings = sum(len(re.findall(r"(?:^|[{,\s-])([A-Za-z_][A-Za-z0-9_]*)\s*:(?:\s|$)", l)) for l in code)
    if comments > max(settings, 1):
        print(f"{path}: {comments} comment lines for {settings} settings")
        bad = 1
sys.exit(bad)
PY
# make help lists only targets that exist.
known=$(make -pRrq -C "$src" -f Makefile : 2>/dev/null | sed -n 's/^\([A-Za-z0-9][A-Za-z0-9_.-]*\):.*/\1/p' | sort -u)
listed=$(make --no-print-directory -C "$src" help | awk '{print $1}')
[ -n "$listed" ] || fail "make help lists nothing"
for target in $listed; do
  grep -qx -- "$target" <<< "$known" || fail "make help lists '$target', which is not a target"
done
mkdir -p "$tmp/repo/docs"
cp "$src/Makefile" "$tmp/repo/" && cp -r "$src/pipelines" "$tmp/repo/"
printf '# Top\n\nSee [the page](docs/page.md#usage) and `make build`.\n' > "$tmp/repo/README.md"
printf '# Page\n\n## Usage\n\nBack to [the top](../README.md#top).\n' > "$tmp/repo/docs/page.md"
/usr/bin/env python3 "$check" "$tmp/repo" > "$tmp/out" 2>&1 || { cat "$tmp/out"; fail "a sound tree was refused"; }
printf '\nA [broken link](docs/gone.md), an [anchor](docs/page.md#nothing) and `make no-such-target`.\n' >> "$tmp/repo/README.md"
/usr/bin/env python3 "$check" "$tmp/repo" > "$tmp/out" 2>&1 && fail "a broken link passed"
for want in "link 'docs/gone.md': no such file" "no heading '#nothing'" "\`make no-such-target\` is not a target"; do
  grep -qF "$want" "$tmp/out" || fail "check-docs does not say: $want ($(cat "$tmp/out"))"
done
finish
