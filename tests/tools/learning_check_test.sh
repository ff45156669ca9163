#!/usr/bin/env bash
# The learning check (slow, about 12 minutes on 2 cores): CSI trained on the demo task
# (data/skills/check_h1.yaml: wave right, wave left, stand on the fixed-base H1, seed 1) must
# perform the commanded skill in >= 90 % of 60 rollouts by csi-match. A label-blind policy
# cannot pass it: it would do one wave for both wave labels (at most 2 of 3 right). The trained
# policy's ONNX export must then reproduce its 200-step trajectories (csi-export, onnx-drive).
set -u
src=$1
build=$2
threshold=${3:-0.9}
source "$(dirname "$0")/common.sh" make
cd "$src" || exit 1
make --no-print-directory BUILD="$build" OUT="$tmp/out" learning-check > "$tmp/make.log" 2>&1 || { tail -20 "$tmp/make.log"; fail "make learning-check"; finish; exit 1; }
d="$tmp/out/demo/check_h1/csi"
python3 - "$d/coverage.json" "$d/transitions.json" "$threshold" <<'PY' || fail "commanded-skill accuracy below the threshold"
import json, sys
coverage, transitions, threshold = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), float(sys.argv[3])
names = coverage["label_names"]
print("accuracy %.3f (threshold %.2f), coverage entropy %.3f" % (coverage["accuracy"], threshold,
      coverage["coverage"]["normalized_entropy"]))
for name, row in zip(names, coverage["confusion"]):
    print("  commanded %-16s matched %s" % (name, " ".join("%.2f" % x for x in row)))
print("transitions %d / %d" % (transitions["transitions"]["occurring"], transitions["transitions"]["possible"]))
sys.exit(0 if coverage["accuracy"] >= threshold else 1)
PY
# The exported policy drives the robot as the checkpoint does: every skill, 200 steps, 1e-3.
python3 - "$tmp/out/demo/check_h1/export/drive.json" <<'PY' || fail "the exported ONNX does not reproduce the checkpoint's trajectories"
import json, sys
drive = json.load(open(sys.argv[1]))
for row in drive["skills"]:
    print("onnx-drive %-12s %d steps, max |difference| %.2e" % (row["skill"], row["steps_compared"], row["max_difference"]))
sys.exit(0 if drive["passed"] and drive["steps"] == 200 else 1)
PY
finish
