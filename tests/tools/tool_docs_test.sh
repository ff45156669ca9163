#!/usr/bin/env bash
# Every tool has its docs page, whose options table is its own --help (scripts/tool-docs.py);
# and the check fails on a stale row and on a missing page.
set -u
bin=$1 src=$2
source "$(dirname "$0")/common.sh" tool-docs
docs=$src/scripts/tool-docs.py
/usr/bin/env python3 "$docs" "$bin" "$src/docs/tools" --check > "$tmp/out" 2>&1 ||
  { cat "$tmp/out"; fail "docs/tools disagrees with the tools' --help (python3 scripts/tool-docs.py build/bin docs/tools)"; }
cp -r "$src/docs/tools" "$tmp/tools"
sed -i 's/| `--log_level` | `TEXT=info` |/| `--log_level` | `TEXT=debug` |/' "$tmp/tools/csi-check.md"
rm "$tmp/tools/csi-curves.md"
/usr/bin/env python3 "$docs" "$bin" "$tmp/tools" --check > "$tmp/out" 2>&1 && fail "a stale table passed"
for want in "csi-check.md: options table differs from \`csi-check --help\`" "no page for csi-curves"; do
  grep -qF "$want" "$tmp/out" || fail "tool-docs does not say: $want ($(cat "$tmp/out"))"
done
# Without --check it rewrites the stale table, leaving the page's prose alone.
/usr/bin/env python3 "$docs" "$bin" "$tmp/tools" > /dev/null 2>&1
cmp -s "$tmp/tools/csi-check.md" "$src/docs/tools/csi-check.md" || fail "the rewritten table differs from the committed page"
finish
