#!/usr/bin/env bash
# csi-sim2sim: an exported policy rolled out in MuJoCo and in Bullet from its ONNX and deploy
# config alone; the trajectories artifact is csi-rollout's (csi-match reads it), and each
# documented failure exits with its code, a one-line error and no output.
set -u
bin=$1
src=$2
python=$3
tool="$bin/csi-sim2sim"
source "$(dirname "$0")/common.sh" csi-sim2sim
cd "$src" || exit 1
"$bin/csi-label" data/skills/demo_bruce.yaml -o "$tmp/demo.npz" --log_level quiet >/dev/null || fail "csi-label"
"$bin/csi-train" --dataset "$tmp/demo.npz" -o "$tmp/run" --iterations 2 --num_envs 8 --horizon 8 --minibatch_size 32 \
  --discriminator_batch 64 --checkpoint_every 2 --log_level warning >/dev/null 2>&1 || fail "csi-train"
"$bin/csi-export" --checkpoint "$tmp/run/checkpoint_2.pt" -o "$tmp/policy.onnx" --log_level quiet >/dev/null || fail "csi-export"

for sim in mujoco bullet; do
  run 0 "rollout in $sim" "$tmp/$sim.npz" -- "$tool" --policy "$tmp/policy.onnx" --simulator "$sim" --num_trajectories 8 \
    --steps 40 --schedule each -o "$tmp/$sim.npz"
  run 0 "csi-match reads the $sim trajectories" "$tmp/$sim.json" -- "$bin/csi-match" --trajectories "$tmp/$sim.npz" \
    --dataset "$tmp/demo.npz" -o "$tmp/$sim.json"
done
"$python" - "$tmp/mujoco.npz" "$tmp/bullet.npz" <<'PY' || fail "the trajectories artifacts"
import json, sys, zipfile
import numpy as np
m, b = np.load(sys.argv[1]), np.load(sys.argv[2])
meta = json.loads(zipfile.ZipFile(sys.argv[1]).read("meta.json"))
assert meta["simulator"] == "mujoco" and meta["deploy_config"].endswith("policy.yaml"), meta
assert json.loads(zipfile.ZipFile(sys.argv[2]).read("meta.json"))["simulator"] == "bullet"
assert m["states"].shape == b["states"].shape == (8, 40, m["states"].shape[2]), m["states"].shape
assert list(m["labels"][:, 0]) == [0, 1, 2, 3, 0, 1, 2, 3], m["labels"][:, 0]
# Two simulators, one start: the first states agree, later ones part.
assert np.allclose(m["states"][:, 0], b["states"][:, 0], atol=1e-5)
assert not np.allclose(m["states"][:, -1], b["states"][:, -1], atol=1e-3)
PY
# The side-by-side report (pipelines/sim2sim.mk's last step) from the two simulators' summaries.
for sim in mujoco bullet; do
  "$bin/csi-check" "$tmp/$sim.json" --falls "$tmp/$sim.npz" -o "$tmp/${sim}_summary.json" --log_level quiet >/dev/null \
    || fail "csi-check $sim"
done
"$python" scripts/sim2sim-table.py bullet="$tmp/bullet_summary.json" mujoco="$tmp/mujoco_summary.json" -o "$tmp/sim2sim.md" \
  --video mujoco="$tmp/mujoco.mp4" >/dev/null || fail "sim2sim-table.py"
grep -q "^| criterion | bullet | mujoco |" "$tmp/sim2sim.md" || fail "the report has no column per simulator"
grep -q "^| Walk Forward | " "$tmp/sim2sim.md" || fail "the report has no row per skill"
grep -q "^| falls (< 0.05) | [0-9.]* of 8 [a-zA-Z]* | [0-9.]* of 8 [a-zA-Z]* |" "$tmp/sim2sim.md" \
  || fail "the report does not say how many trajectories its falls are of: $(grep '^| falls' "$tmp/sim2sim.md")"
"$python" scripts/sim2sim-table.py bullet="$tmp/policy.yaml" -o "$tmp/bad.md" 2>/dev/null
[ $? -eq 4 ] && [ ! -e "$tmp/bad.md" ] || fail "sim2sim-table.py took a file that is no summary"

# The estimator-free variant: its deploy config's layout lacks root_linear_velocity, and
# csi-sim2sim (and onnx-drive) build that layout.
"$bin/csi-train" --dataset "$tmp/demo.npz" -o "$tmp/run_ef" --iterations 2 --num_envs 8 --horizon 8 --minibatch_size 32 \
  --discriminator_batch 64 --checkpoint_every 2 --estimator_free --log_level warning >/dev/null 2>&1 || fail "csi-train --estimator_free"
"$bin/csi-export" --checkpoint "$tmp/run_ef/checkpoint_2.pt" -o "$tmp/ef.onnx" --log_level quiet >/dev/null || fail "csi-export estimator-free"
grep -q "root_linear_velocity" "$tmp/ef.yaml" && fail "the estimator-free deploy config lists root_linear_velocity"
run 0 "an estimator-free policy in mujoco" "$tmp/ef.npz" -- "$tool" --policy "$tmp/ef.onnx" --simulator mujoco --num_trajectories 2 \
  --steps 10 -o "$tmp/ef.npz"
run 0 "onnx-drive on the estimator-free layout" "$tmp/ef.csv" -- "$bin/onnx-drive" "$tmp/ef.onnx" "$tmp/ef.yaml" \
  data/robots/bruce/bruce.yaml --steps 5 -o "$tmp/ef.csv"

run 2 "an unknown simulator" "$tmp/x.npz" -- "$tool" --policy "$tmp/policy.onnx" --simulator ode -o "$tmp/x.npz"
grep -q "'ode'" "$tmp/stderr" || fail "the error does not name the simulator"
run 3 "a missing policy" "$tmp/x.npz" -- "$tool" --policy "$tmp/none.onnx" -o "$tmp/x.npz"
printf 'format: something-else\n' > "$tmp/other.yaml"
run 4 "a file that is no deploy config" "$tmp/x.npz" -- "$tool" --policy "$tmp/policy.onnx" --deploy_config "$tmp/other.yaml" -o "$tmp/x.npz"
sed 's/^format_version: 1/format_version: 99/' "$tmp/policy.yaml" > "$tmp/v99.yaml"
run 4 "a deploy config of another version" "$tmp/x.npz" -- "$tool" --policy "$tmp/policy.onnx" --deploy_config "$tmp/v99.yaml" -o "$tmp/x.npz"
grep -q "version 99" "$tmp/stderr" || fail "the error does not name the version"
run 4 "another robot's deploy config" "$tmp/x.npz" -- "$tool" --policy "$tmp/policy.onnx" --robot data/robots/aliengo/aliengo.yaml -o "$tmp/x.npz"
# Values a deploy config cannot mean, each refused naming the key and the value (a 1e8 PD
# steps per policy step would hang, a kp of nan would simulate nothing).
for edit in 's/^\(  pd_steps_per_policy_step:\).*/\1 100000000/' 's/^\(  physics_dt:\).*/\1 0/' 's/^\(  friction:\).*/\1 -1/' \
            's/^\(  scale:\).*/\1 1e308/' '0,/^\(    kp:\).*/s//\1 .nan/' 's/^\(  physics_dt:\).*/\1 [1, 2]/'; do
  sed "$edit" "$tmp/policy.yaml" > "$tmp/bad.yaml"
  cmp -s "$tmp/bad.yaml" "$tmp/policy.yaml" && fail "the edit $edit changed nothing"
  run 4 "a deploy config edited by $edit" "$tmp/x.npz" -- "$tool" --policy "$tmp/policy.onnx" --deploy_config "$tmp/bad.yaml" -o "$tmp/x.npz"
  grep -q "bad.yaml" "$tmp/stderr" || fail "the error for $edit does not name the file"
done
grep -q "physics_dt" "$tmp/stderr" || fail "the error for a list physics_dt does not name the key"
head -c 100 "$tmp/policy.onnx" > "$tmp/cut.onnx"
cp "$tmp/policy.yaml" "$tmp/cut.yaml"
run 4 "a truncated ONNX" "$tmp/x.npz" -- "$tool" --policy "$tmp/cut.onnx" -o "$tmp/x.npz"

# onnx-drive reads the deploy config through the same reader: the same values refused the same
# way (exit 4 naming the file), a start height no robot stands at among them, and no CSV left.
tool_name=onnx-drive
for edit in 's/^\(  pd_steps_per_policy_step:\).*/\1 100000000/' 's/^\(  friction:\).*/\1 -1/' '0,/^\(    kp:\).*/s//\1 .nan/' \
            's/^\(  start_height:\).*/\1 1e20/' 's/^\(  start_height:\).*/\1 -1/' 's/^\(  physics_dt:\).*/\1 [1, 2]/'; do
  sed "$edit" "$tmp/policy.yaml" > "$tmp/bad.yaml"
  cmp -s "$tmp/bad.yaml" "$tmp/policy.yaml" && fail "the edit $edit changed nothing"
  run 4 "onnx-drive on a deploy config edited by $edit" "$tmp/d.csv" -- "$bin/onnx-drive" "$tmp/policy.onnx" "$tmp/bad.yaml" \
    data/robots/bruce/bruce.yaml --steps 5 -o "$tmp/d.csv"
  grep -q "bad.yaml" "$tmp/stderr" || fail "onnx-drive's error for $edit does not name the file"
done
run 4 "onnx-drive on a truncated ONNX" "$tmp/d.csv" -- "$bin/onnx-drive" "$tmp/cut.onnx" "$tmp/policy.yaml" \
  data/robots/bruce/bruce.yaml --steps 5 -o "$tmp/d.csv"
run 2 "onnx-drive with a skill the policy lacks" "$tmp/d.csv" -- "$bin/onnx-drive" "$tmp/policy.onnx" "$tmp/policy.yaml" \
  data/robots/bruce/bruce.yaml --skill Fly -o "$tmp/d.csv"
grep -q "'Fly'" "$tmp/stderr" || fail "onnx-drive's error does not name the skill"
run 4 "onnx-drive with another robot" "$tmp/d.csv" -- "$bin/onnx-drive" "$tmp/policy.onnx" "$tmp/policy.yaml" \
  data/robots/aliengo/aliengo.yaml -o "$tmp/d.csv"
finish
