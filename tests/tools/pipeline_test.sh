#!/usr/bin/env bash
# The Makefile pipelines: `make -n` of every full experiment lists its stages; the demo at smoke
# scale ends with the videos, the metrics JSON and the report, and a second make has nothing to
# do; a failing stage stops the pipeline with its error and leaves no output; `make data`
# fails clearly offline.
set -u
src=$1
build=$2
source "$(dirname "$0")/common.sh" make
cd "$src" || exit 1
mk=(make --no-print-directory BUILD="$build" OUT="$tmp/out")

for task in h_locomotion h_walkstyle q_locomotion h_interaction; do
  "${mk[@]}" -n "$task" SCALE=full > "$tmp/plan" 2>&1 || fail "make -n $task"
  count() { grep -c "bin/$1 " "$tmp/plan"; }
  # Five methods; per method a uniform and a switch rollout plus the 10 separate APD rollouts,
  # two matches, APD over the 10 (apd.json) and over subsets of the one (apd_subsets.json).
  [ "$(count csi-label)" -eq 1 ] && [ "$(count csi-train)" -eq 5 ] && [ "$(count csi-rollout)" -eq 60 ] &&
    [ "$(count csi-match)" -eq 10 ] && [ "$(count csi-apd)" -eq 10 ] && [ "$(count csi-render)" -eq 5 ] &&
    [ "$(count csi-report)" -eq 1 ] || fail "$task: make -n does not list label, 5 trainings, 60 rollouts, 10 matches, 10 APD, 5 videos, 1 report"
  for method in csi baseline-i baseline-ii camp calm; do
    grep -q -- "--method $method --iterations 15259 --num_envs 4096" "$tmp/plan" || fail "$task: no full-budget training of $method"
    grep -q -- "bin/csi-apd --trajectories [^ ]*/$method/apd_rollouts/seed_1.npz .*seed_10.npz -o [^ ]*/$method/apd.json" "$tmp/plan" ||
      fail "$task: $method's APD is not over the 10 separate rollouts"
  done
  grep -q -- "--paper_task" "$tmp/plan" || fail "$task: the report lacks the paper's APD column"
done
"${mk[@]}" -n scalability SCALE=full > "$tmp/plan" 2>&1 && [ "$(grep -c 'bin/csi-train ' "$tmp/plan")" -eq 1 ] || fail "scalability: not one CSI training"
"${mk[@]}" -n language SCALE=full > "$tmp/plan" 2>&1 && grep -q "bin/csi-command .*paper_commands.txt" "$tmp/plan" || fail "language: no csi-command stage"
# The shipped models are read as committed: the full demo trains its H1 check alone, and neither
# it nor a sim-to-sim report of a shipped model retrains or rewrites anything under models/.
"${mk[@]}" -n demo-artifacts SCALE=full > "$tmp/plan" 2>&1 || fail "make -n demo-artifacts SCALE=full"
[ "$(grep -c 'bin/csi-train ' "$tmp/plan")" -eq 1 ] || fail "the full demo trains more than its H1 check"
grep -E -- "(-o|--slim_checkpoint) models/|^cp .* models/" "$tmp/plan" && fail "the full demo writes under models/"
"${mk[@]}" -n sim2sim CHECKPOINT=models/aliengo_gaits/model.pt > "$tmp/plan" 2>&1 || fail "make -n sim2sim of the shipped model"
grep -q 'bin/csi-train ' "$tmp/plan" && fail "sim2sim of the shipped model retrains it"
"${mk[@]}" -n models-aliengo_gaits SCALE=full > "$tmp/plan" 2>&1 && grep -q "^cp .* models/aliengo_gaits/$" "$tmp/plan" ||
  fail "make models-aliengo_gaits does not install its model into models/"
"${mk[@]}" -n demo-artifacts SCALE=bogus > "$tmp/plan" 2>&1 && fail "SCALE=bogus accepted"

echo "smoke demo (about a minute)"
"${mk[@]}" demo-artifacts SCALE=smoke > "$tmp/demo.log" 2>&1 || { tail -20 "$tmp/demo.log"; fail "make demo-artifacts SCALE=smoke"; }
d="$tmp/out/demo/check_h1"
for f in report.md report.json commanded.mp4 csi/rollout.mp4 csi/coverage.json csi/transitions.json csi/apd.json \
         export/policy.onnx export/policy.yaml export/drive.json; do
  [ -s "$d/$f" ] || fail "demo did not write $f"
done
grep -q "Language-directed rollout" "$d/report.md" || fail "demo report lacks the language section"
grep -q "Matching protocol: grouped distance" "$d/report.md" || fail "demo report does not name the matching protocol"
grep -q "## Motion by skill: csi" "$d/report.md" || fail "demo report lacks the motion table"
grep -qF "| skill | forward | lateral | yaw rate | drift | falls | margin | passed |" "$d/report.md" ||
  fail "demo report's motion table lacks the margin"
grep -q "The paper's claims against these numbers" "$d/report.md" && grep -q '"verdict"' "$d/report.json" ||
  fail "demo report does not judge the paper's claims"
# Step 7: the shipped AlienGo gaits driven by text, with no training (its sources in SHARED_DATA).
if [ -d "$src/../shared/data/reference/amp_for_hardware_aliengo" ]; then
  [ -s "$tmp/out/demo/models/aliengo_gaits/commanded.mp4" ] || fail "demo did not drive the shipped AlienGo gaits"
  grep -q "## AlienGo gaits driven by text" "$d/report.md" && grep -q "| walk backwards | Trot Backward |" "$d/report.md" ||
    fail "demo report lacks the shipped AlienGo's commands"
else
  echo "skip: the shipped AlienGo in the demo (no ../shared/data/reference/amp_for_hardware_aliengo)"
fi
"${mk[@]}" -q demo-artifacts SCALE=smoke ||
  fail "a second make demo-artifacts would do something: $("${mk[@]}" -n -d demo-artifacts SCALE=smoke 2>&1 |
    grep -E "newer than|does not exist|Must remake" | head -5)"
echo "ok: smoke demo, then nothing to do"

# A failing stage: the CMU mocap is missing, csi-label exits 3, nothing after it runs.
"${mk[@]}" h_locomotion SCALE=smoke DATA_DIR="$tmp/no_data" > "$tmp/fail.log" 2>&1 && fail "h_locomotion without data succeeded"
grep -q "Error 3" "$tmp/fail.log" || fail "the failing stage's exit code 3 is not reported: $(tail -3 "$tmp/fail.log")"
grep -q "make data" "$tmp/fail.log" || fail "no hint to run make data"
[ -e "$tmp/out/experiments/h_locomotion/dataset.npz" ] && fail "a failed csi-label left its dataset"
ls "$tmp/out/experiments/h_locomotion/"*/run* >/dev/null 2>&1 && fail "training ran after a failed stage"
echo "ok: a failing stage stops the pipeline"

# make data offline (a port nobody listens on): exit 3 with a hint, no partial file.
"${mk[@]}" data DATA_DIR="$tmp/dl" CMU_URL=http://127.0.0.1:9/allasfamc.zip > "$tmp/data.log" 2>&1 && fail "make data offline succeeded"
grep -q "fetch-data: error: cannot download" "$tmp/data.log" || fail "make data: no clear error offline"
ls "$tmp/dl/cmu/"*.part >/dev/null 2>&1 && fail "make data left a partial download"
echo "ok: make data fails clearly offline"
finish
