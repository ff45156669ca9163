#!/usr/bin/env bash
# csi-export: a trained checkpoint as ONNX and TorchScript with its deploy config; the ONNX
# passes onnx.checker, the TorchScript loads in PyTorch, csi-inspect describes the ONNX,
# onnx-drive (OpenCV DNN + the deploy config alone) reproduces csi-rollout's trajectories of the
# checkpoint, and documented failures.
set -u
bin=$1
src=$2
python=$3
tool="$bin/csi-export"
source "$(dirname "$0")/common.sh" csi-export
cd "$src" || exit 1
"$bin/csi-label" data/skills/demo_bruce.yaml -o "$tmp/demo.npz" --log_level quiet >/dev/null || fail "csi-label"
"$bin/csi-train" --dataset "$tmp/demo.npz" -o "$tmp/run" --iterations 2 --num_envs 8 --horizon 8 --minibatch_size 32 \
  --discriminator_batch 64 --checkpoint_every 2 --log_level warning >/dev/null 2>&1 || fail "csi-train"
ckpt="$tmp/run/checkpoint_2.pt"

run 0 "export onnx" - -- "$tool" --checkpoint "$ckpt" -o "$tmp/policy.onnx"
[ -s "$tmp/policy.onnx" ] && [ -s "$tmp/policy.yaml" ] || fail "no policy.onnx and policy.yaml"
grep -q "^format: csi-deploy" "$tmp/policy.yaml" || fail "policy.yaml lacks its format"
grep -q "Walk Forward" "$tmp/policy.yaml" || fail "policy.yaml lacks the skill names"
grep -q "captions: \[" "$tmp/policy.yaml" || fail "policy.yaml lacks the captions"
"$python" - "$tmp/policy.onnx" "$tmp/policy.yaml" <<'PY' || fail "onnx.checker or the deploy config"
import sys, onnx
model = onnx.load(sys.argv[1])
onnx.checker.check_model(model, full_check=True)
assert [i.name for i in model.graph.input] == ["observation", "skill"], model.graph.input
assert [o.name for o in model.graph.output] == ["action", "joint_targets"]
meta = {p.key: p.value for p in model.metadata_props}
assert meta["csi_deploy_config"] == open(sys.argv[2]).read(), "the embedded config differs from policy.yaml"
print("onnx.checker: ok, opset", model.opset_import[0].version)
PY
mkdir -p "$tmp/ts"
run 0 "export torchscript" - -- "$tool" --checkpoint "$ckpt" -o "$tmp/ts/policy.pt" --format torchscript \
  --deploy_config "$tmp/ts/deploy.yaml"
[ -s "$tmp/ts/policy.pt" ] && [ -s "$tmp/ts/deploy.yaml" ] || fail "no torchscript policy.pt and deploy.yaml"
"$python" - "$tmp/ts/policy.pt" "$tmp/ts/deploy.yaml" <<'PY' || fail "PyTorch cannot load the TorchScript export"
import sys, torch
extra = {"policy.yaml": ""}
m = torch.jit.load(sys.argv[1], _extra_files=extra)
assert extra["policy.yaml"].decode() == open(sys.argv[2]).read(), "the embedded config differs from deploy.yaml"
import yaml
config = yaml.safe_load(open(sys.argv[2]))
no, nq, skills = config["observation"]["size"], len(config["joints"]), len(config["skills"])
action, targets = m(torch.zeros(1, no), torch.eye(skills)[:1])
assert action.shape == (1, nq) and targets.shape == (1, nq), (action.shape, targets.shape)
print("torch.jit.load: ok")
PY

# A slim checkpoint (a shipped model's model.pt): no optimiser states, a third of the size, and
# csi-rollout rolls it out exactly as the full one.
mkdir -p "$tmp/slim"
run 0 "export with a slim checkpoint" - -- "$tool" --checkpoint "$ckpt" -o "$tmp/slim/policy.onnx" --slim_checkpoint "$tmp/slim/model.pt"
[ "$(stat -c %s "$tmp/slim/model.pt")" -lt "$(( $(stat -c %s "$ckpt") / 2 ))" ] || fail "the slim checkpoint is not smaller"
grep -q '"slim": *true' "$tmp/slim/model.pt.json" || fail "the slim checkpoint's header does not say so"
for c in "$ckpt" "$tmp/slim/model.pt"; do
  "$bin/csi-rollout" --checkpoint "$c" --dataset "$tmp/demo.npz" -o "$tmp/slim/$(basename "$c" .pt).npz" --num_trajectories 2 \
    --steps 10 --log_level quiet >/dev/null || fail "rollout of $c"
done
"$python" -c "import numpy as np, sys; assert np.array_equal(np.load(sys.argv[1])['states'], np.load(sys.argv[2])['states'])" \
  "$tmp/slim/checkpoint_2.npz" "$tmp/slim/model.npz" || fail "the slim checkpoint rolls out otherwise"
# The compatibility rule: a model of a format version this build does not read is refused (exit 4)
# naming both versions and the command recorded to retrain it.
run 0 "a slim checkpoint with its retrain command" - -- "$tool" --checkpoint "$ckpt" -o "$tmp/slim/r.onnx" \
  --slim_checkpoint "$tmp/slim/old.pt" --retrain "make models-demo"
"$python" -c "import json, sys; p = sys.argv[1]; h = json.load(open(p)); h['format_version'] = 0; json.dump(h, open(p, 'w'))" \
  "$tmp/slim/old.pt.json"
tool_name=csi-rollout
run 4 "a model of an older format version" "$tmp/slim/old.npz" -- "$bin/csi-rollout" --checkpoint "$tmp/slim/old.pt" \
  --dataset "$tmp/demo.npz" -o "$tmp/slim/old.npz" --num_trajectories 1 --steps 2
tool_name=csi-export
grep -q "format_version 0 is older than this build reads (1)" "$tmp/stderr" || fail "the refusal does not name both versions"
grep -q "make models-demo" "$tmp/stderr" || fail "the refusal does not name the retrain command"
run 2 "--retrain without --slim_checkpoint" "$tmp/r2.onnx" -- "$tool" --checkpoint "$ckpt" -o "$tmp/r2.onnx" --retrain "make x"
run 2 "a slim checkpoint onto the checkpoint" "$tmp/s.onnx" -- "$tool" --checkpoint "$ckpt" -o "$tmp/s.onnx" --slim_checkpoint "$ckpt"
run 0 "inspect the onnx" - -- "$bin/csi-inspect" "$tmp/policy.onnx"
for want in "opset 10" "observation" "joint_targets" "policy_rate_hz"; do
  grep -q "$want" "$tmp/stdout" || fail "csi-inspect policy.onnx does not print '$want'"
done

# The exported graph drives the robot as the checkpoint does, from the ONNX and the deploy config
# alone (scripts/check-export-drive.py: onnx-drive against csi-rollout --default_start, every
# skill). This 2-iteration BRUCE policy falls after ~85 steps and csi-rollout then resets the
# robot, so the comparison ends at the fall; the 200 steps of a trained policy are checked by
# tools/learning-check (the demo's H1).
"$python" scripts/check-export-drive.py --bin "$bin" --checkpoint "$ckpt" --onnx "$tmp/policy.onnx" \
  --robot data/robots/bruce/bruce.yaml --dataset "$tmp/demo.npz" -o "$tmp/drive.json" || fail "check-export-drive"
"$python" - "$tmp/drive.json" <<'PY' || fail "onnx-drive does not reproduce csi-rollout up to the fall"
import json, sys
rows = json.load(open(sys.argv[1]))["skills"]
assert len(rows) == 4 and all(r["passed"] and r["max_difference_agree_steps"] < 1e-3
                              and r["steps_compared"] >= 50 and r["joint_range_rad"] > 0.01
                              for r in rows), rows
PY

tool_name=onnx-drive
for steps in abc 12abc 0; do
  run 2 "onnx-drive --steps $steps" "$tmp/d.csv" -- "$bin/onnx-drive" "$tmp/policy.onnx" "$tmp/policy.yaml" \
    data/robots/bruce/bruce.yaml --steps "$steps" -o "$tmp/d.csv"
  grep -q "Value $steps " "$tmp/stderr" || fail "onnx-drive --steps $steps: the error does not name the value"
done
# A drive whose output cannot be written (a directory in its place) leaves no partial .tmp.
mkdir "$tmp/taken.csv"
run 1 "onnx-drive onto a directory" - -- "$bin/onnx-drive" "$tmp/policy.onnx" "$tmp/policy.yaml" \
  data/robots/bruce/bruce.yaml --steps 5 -o "$tmp/taken.csv"
[ -e "$tmp/taken.csv.tmp" ] && fail "onnx-drive left taken.csv.tmp"
# A checkpoint damaged inside its pickled structure (8 bytes zeroed at points of data.pkl; the
# value probe reached TorchScript's type parser this way, exit 1) is refused as damaged (exit 4),
# or, where the bytes change nothing it reads, validates.
tool_name=csi-inspect
for k in 1 2 3 4 5 6 7 8; do
  "$python" - "$ckpt" "$tmp/pkl.pt" "$k" <<'PY'
import shutil, sys, zipfile
src, dst, k = sys.argv[1], sys.argv[2], int(sys.argv[3])
info = next(i for i in zipfile.ZipFile(src).infolist() if i.filename.endswith("data.pkl"))
data = bytearray(open(src, "rb").read())
start = info.header_offset + 30 + len(info.filename) + len(info.extra)
at = start + k * info.file_size // 9
data[at:at + 8] = bytes(8)
open(dst, "wb").write(bytes(data))
PY
  cp "$ckpt.json" "$tmp/pkl.pt.json"
  "$bin/csi-inspect" --validate "$tmp/pkl.pt" > "$tmp/stdout" 2> "$tmp/stderr"
  code=$?
  [ "$code" -eq 0 ] || [ "$code" -eq 4 ] || fail "a checkpoint damaged in data.pkl (point $k): exit $code: $(grep error "$tmp/stderr")"
  [ "$code" -eq 0 ] || grep -q "^csi-inspect: error: .*pkl.pt: " "$tmp/stderr" || fail "point $k: no one-line error naming the file"
done
tool_name=csi-export
run 2 "unknown format" "$tmp/x.onnx" -- "$tool" --checkpoint "$ckpt" -o "$tmp/x.onnx" --format tflite
run 2 "onnx to a .pt" "$tmp/x.pt" -- "$tool" --checkpoint "$ckpt" -o "$tmp/x.pt"
run 2 "wrong robot" "$tmp/r.onnx" -- "$tool" --checkpoint "$ckpt" -o "$tmp/r.onnx" --robot data/robots/h1/h1.yaml
[ -e "$tmp/r.yaml" ] && fail "wrong robot: left a deploy config"
run 3 "missing checkpoint" "$tmp/m.onnx" -- "$tool" --checkpoint "$tmp/none.pt" -o "$tmp/m.onnx"
cp "$ckpt.json" "$tmp/damaged.pt.json"
echo "damaged" > "$tmp/damaged.pt"
run 4 "damaged checkpoint" "$tmp/d.onnx" -- "$tool" --checkpoint "$tmp/damaged.pt" -o "$tmp/d.onnx"
[ -e "$tmp/d.yaml" ] && fail "damaged checkpoint: left a deploy config"
echo "not a model" > "$tmp/text.onnx"
tool_name=csi-inspect run 4 "inspect a damaged onnx" - -- "$bin/csi-inspect" "$tmp/text.onnx"
finish
