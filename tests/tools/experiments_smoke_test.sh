#!/usr/bin/env bash
# make experiments SCALE=smoke on stand-in mocap (scripts/make-standin-data.py, built from
# ../shared/data because `make data` needs the internet): all five methods train on every task,
# each task's report has a row per method and judges the paper's three claims, and the
# scalability and language reports exist. Plumbing, not learning: the stand-in clips are walks.
set -u
src=$1
build=$2
source "$(dirname "$0")/common.sh" make
shared="$src/../shared/data"
if [ ! -f "$shared/mocap/cmu/asf_amc/02_01.amc" ]; then
  echo "skip: no shared data at $shared"
  exit 77
fi
cd "$src" || exit 1
python3 scripts/make-standin-data.py "$shared" "$tmp/data" > /dev/null || fail "stand-in data"
make --no-print-directory BUILD="$build" OUT="$tmp/out" DATA_DIR="$tmp/data" experiments SCALE=smoke \
  > "$tmp/experiments.log" 2>&1 || { tail -30 "$tmp/experiments.log"; fail "make experiments SCALE=smoke"; }
for task in h_locomotion h_walkstyle q_locomotion h_interaction; do
  report="$tmp/out/experiments/$task/report.md"
  [ -s "$report" ] || { fail "$task: no report"; continue; }
  for method in csi baseline-i baseline-ii camp calm; do
    grep -q "^| $method |" "$report" || fail "$task: the report has no row for $method"
  done
  [ "$(grep -c '^| CSI' "$report")" -ge 3 ] || fail "$task: the report does not judge the three claims"
  grep "^| CSI" "$report" | grep -q "not measured" && fail "$task: a claim was not measured with every method run"
  echo "ok: $task"
done
[ -s "$tmp/out/experiments/scalability_h1/report.md" ] || fail "no scalability report"
grep -q "^| csi |" "$tmp/out/experiments/scalability_h1/report.md" || fail "scalability: no CSI row"
ls "$tmp/out/experiments/language/report.md" >/dev/null 2>&1 || fail "no language report"
finish
