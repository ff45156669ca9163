#!/usr/bin/env bash
# csi-rollout, csi-match, csi-apd: the evaluation chain on a tiny trained policy, and failures.
set -u
bin=$1
src=$2
source "$(dirname "$0")/common.sh" csi-rollout
cd "$src" || exit 1
"$bin/csi-label" data/skills/demo_bruce.yaml -o "$tmp/demo.npz" --log_level quiet >/dev/null || fail "csi-label"
"$bin/csi-train" --dataset "$tmp/demo.npz" -o "$tmp/run" --iterations 2 --num_envs 8 --horizon 8 --minibatch_size 32 \
  --discriminator_batch 32 --discriminator_updates 1 --checkpoint_every 1 --eval_trajectories 4 --eval_steps 6 \
  --log_level quiet >/dev/null || fail "csi-train"
# Evaluation rollouts at each checkpoint: a header and one row per checkpoint.
[ "$(wc -l < "$tmp/run/eval.csv")" -eq 3 ] || fail "eval.csv does not hold a header and 2 rows"
head -1 "$tmp/run/eval.csv" | grep -q "^iteration,env_steps,accuracy,fall_rate,coverage_entropy,motion_passed,matched_0" ||
  fail "eval.csv header: $(head -1 "$tmp/run/eval.csv")"
head -1 "$tmp/run/eval.csv" | grep -q ",motion_margin$" || fail "eval.csv lacks the motion margin: $(head -1 "$tmp/run/eval.csv")"
grep -q '"margin"' "$tmp/run/best.json" || fail "best.json lacks the margin: $(cat "$tmp/run/best.json")"
# The best checkpoint so far, with the record of which one and why.
[ -s "$tmp/run/checkpoint_best.pt" ] && [ -s "$tmp/run/checkpoint_best.pt.json" ] || fail "no checkpoint_best.pt"
grep -q '"checkpoint": "checkpoint_[12].pt"' "$tmp/run/best.json" && grep -q '"skills_passed"' "$tmp/run/best.json" ||
  fail "best.json: $(cat "$tmp/run/best.json")"
# A resumed run keeps a best from before its checkpoint and drops one from after it.
for kept in 1 99; do
  cp -r "$tmp/run" "$tmp/resumed_$kept"
  printf '{"checkpoint": "checkpoint_%s.pt", "iteration": %s, "skills_passed": 99, "accuracy": 1, "fall_rate": 0}\n' \
    "$kept" "$kept" > "$tmp/resumed_$kept/best.json"
  "$bin/csi-train" --dataset "$tmp/demo.npz" -o "$tmp/resumed_$kept" --resume --iterations 3 --num_envs 8 --horizon 8 \
    --minibatch_size 32 --discriminator_batch 32 --discriminator_updates 1 --checkpoint_every 1 --eval_trajectories 4 \
    --eval_steps 6 --log_level quiet >/dev/null || fail "csi-train --resume"
done
grep -q '"iteration": 1,' "$tmp/resumed_1/best.json" || fail "resume lost the best of iteration 1: $(cat "$tmp/resumed_1/best.json")"
grep -q '"iteration": 3,' "$tmp/resumed_99/best.json" || fail "resume kept a best from after its checkpoint"
head -1 "$tmp/run/log.csv" | grep -q "penalty_scale,reward_skill_velocity,w_skill_velocity" || fail "log.csv lacks the schedule columns"
ck="$tmp/run/checkpoint_2.pt"
# scripts/check-checkpoints.py: the check of each checkpoint into one table; a second call
# reuses the checks it finds; bad arguments exit 2 and write nothing.
checks=(python3 "$src/scripts/check-checkpoints.py" "$tmp/run" --dataset "$tmp/demo.npz" -o "$tmp/checks"
        --trajectories 4 --steps 6 --bin "$bin")
run 0 "check-checkpoints" - -- "${checks[@]}"
[ "$(grep -c '^| [12] (' "$tmp/checks/checks.md")" -eq 2 ] && [ -s "$tmp/checks/2/summary.json" ] &&
  [ ! -e "$tmp/checks/2/rollouts.npz" ] || fail "check-checkpoints: $(cat "$tmp/checks/checks.md")"
python3 -c "import json, sys; rows = json.load(open(sys.argv[1])); assert [r['iteration'] for r in rows] == [1, 2]" \
  "$tmp/checks/checks.json" || fail "check-checkpoints: checks.json"
touch -d '2000-01-01' "$tmp/checks/1/summary.json"
run 0 "check-checkpoints again" - -- "${checks[@]}"
[ "$(stat -c %Y "$tmp/checks/1/summary.json")" = "$(date -d '2000-01-01' +%s)" ] || fail "check-checkpoints checked 1 again"
for bad in "--from 99" "--every 0" "--dataset $tmp/none.npz"; do
  python3 "$src/scripts/check-checkpoints.py" "$tmp/run" --dataset "$tmp/demo.npz" -o "$tmp/checks_bad" --bin "$bin" \
    $bad >/dev/null 2>"$tmp/stderr"
  got=$?
  [ "$got" -eq 2 ] && grep -q "^check-checkpoints: error: " "$tmp/stderr" && [ ! -e "$tmp/checks_bad" ] ||
    fail "check-checkpoints $bad: exit $got, $(cat "$tmp/stderr")"
done
run 0 "rollout of the best checkpoint" - -- "$bin/csi-rollout" --checkpoint "$tmp/run/checkpoint_best.pt" --dataset "$tmp/demo.npz" -o "$tmp/best.npz" --num_trajectories 2 --steps 5
run 0 "rollout, random labels" - -- "$bin/csi-rollout" --checkpoint "$ck" --dataset "$tmp/demo.npz" -o "$tmp/random.npz" --num_trajectories 12 --steps 20
run 0 "rollout, label switches" - -- "$bin/csi-rollout" --checkpoint "$ck" --dataset "$tmp/demo.npz" -o "$tmp/switch.npz" --num_trajectories 12 --steps 20 --schedule switch
run 0 "rollout, each skill in turn" - -- "$bin/csi-rollout" --checkpoint "$ck" --dataset "$tmp/demo.npz" -o "$tmp/each.npz" --num_trajectories 4 --steps 10 --schedule each
"$bin/csi-inspect" "$tmp/each.npz" --log_level quiet | grep -q "root_pos *float32 *(4, 10, 3)" || fail "trajectories lack root_pos (4, 10, 3)"
run 2 "bad schedule" "$tmp/out.npz" -- "$bin/csi-rollout" --checkpoint "$ck" -o "$tmp/out.npz" --schedule sometimes
run 2 "label out of range" "$tmp/out.npz" -- "$bin/csi-rollout" --checkpoint "$ck" --dataset "$tmp/demo.npz" -o "$tmp/out.npz" --schedule list --labels 9
run 3 "missing checkpoint" "$tmp/out.npz" -- "$bin/csi-rollout" --checkpoint "$tmp/none.pt" -o "$tmp/out.npz"

tool_name=csi-match
run 0 "match" - -- "$bin/csi-match" --trajectories "$tmp/switch.npz" --dataset "$tmp/demo.npz" -o "$tmp/m.json" --plots "$tmp/m"
for f in m.json m_coverage.png m_confusion.png m_transitions.png; do [ -s "$tmp/$f" ] || fail "match did not write $f"; done
grep -q '"transitions"' "$tmp/m.json" || fail "no transition matrix for a switch schedule"
grep -q '"distance": "grouped"' "$tmp/m.json" || fail "the default distance is not grouped"
grep -q '"fall_rate"' "$tmp/m.json" && grep -q '"motion"' "$tmp/m.json" || fail "no motion check in the metrics"
# Without --dataset: the one the trajectories record (their policy's), and the same metrics.
run 0 "match, the recorded dataset" - -- "$bin/csi-match" --trajectories "$tmp/switch.npz" -o "$tmp/m_recorded.json"
cmp -s "$tmp/m.json" "$tmp/m_recorded.json" || fail "match without --dataset differs from match with the recorded one"
mv "$tmp/demo.npz" "$tmp/demo_moved.npz"
run 3 "match, the recorded dataset moved" "$tmp/out.json" -- "$bin/csi-match" --trajectories "$tmp/switch.npz" -o "$tmp/out.json"
grep -q "demo.npz' that .* records does not exist" "$tmp/stderr" || fail "a moved dataset is not named: $(cat "$tmp/stderr")"
mv "$tmp/demo_moved.npz" "$tmp/demo.npz"
run 0 "match, raw distance" - -- "$bin/csi-match" --trajectories "$tmp/random.npz" --dataset "$tmp/demo.npz" -o "$tmp/raw.json" --distance raw
grep -q '"distance": "raw"' "$tmp/raw.json" || fail "--distance raw is not recorded"
run 2 "unknown distance" "$tmp/out.json" -- "$bin/csi-match" --trajectories "$tmp/random.npz" --dataset "$tmp/demo.npz" -o "$tmp/out.json" --distance cosine
run 2 "negative tolerance" "$tmp/out.json" -- "$bin/csi-match" --trajectories "$tmp/random.npz" --dataset "$tmp/demo.npz" -o "$tmp/out.json" --speed_tolerance -1
"$bin/csi-label" data/skills/demo_h1.yaml -o "$tmp/h1.npz" --log_level quiet >/dev/null || fail "csi-label h1"
run 4 "dataset of another robot" "$tmp/out.json" -- "$bin/csi-match" --trajectories "$tmp/random.npz" --dataset "$tmp/h1.npz" -o "$tmp/out.json"
: > "$tmp/empty.npz"
run 4 "empty trajectories file" "$tmp/out.json" -- "$bin/csi-match" --trajectories "$tmp/empty.npz" --dataset "$tmp/demo.npz" -o "$tmp/out.json"
run 4 "a dataset given as trajectories" "$tmp/out.json" -- "$bin/csi-match" --trajectories "$tmp/demo.npz" --dataset "$tmp/demo.npz" -o "$tmp/out.json"

tool_name=csi-curves
run 0 "curves" - -- "$bin/csi-curves" "$tmp/run" -o "$tmp/curves.png"
[ -s "$tmp/curves.png" ] || fail "csi-curves wrote no PNG"
run 3 "curves of a directory without log.csv" "$tmp/out.png" -- "$bin/csi-curves" "$tmp" -o "$tmp/out.png"
run 2 "curves to a non-PNG name" - -- "$bin/csi-curves" "$tmp/run" -o "$tmp/curves.jpg"
cp -r "$tmp/run" "$tmp/cut"
echo "3,1,oops" >> "$tmp/cut/eval.csv"
run 4 "curves of a damaged eval.csv" "$tmp/out.png" -- "$bin/csi-curves" "$tmp/cut" -o "$tmp/out.png"

tool_name=csi-apd
run 0 "apd" - -- "$bin/csi-apd" --trajectories "$tmp/random.npz" -o "$tmp/a.json" --sample_size 6
grep -q '"apd_mean"' "$tmp/a.json" || fail "no APD in the output"
run 0 "apd over two rollouts" - -- "$bin/csi-apd" --trajectories "$tmp/random.npz" "$tmp/switch.npz" -o "$tmp/a2.json"
grep -q '"protocol": "files"' "$tmp/a2.json" && grep -q '"without_falls"' "$tmp/a2.json" && grep -q '"fall_rate"' "$tmp/a2.json" ||
  fail "apd over two rollouts: no files protocol, without_falls or fall_rate in $(cat "$tmp/a2.json")"
run 4 "apd of an empty file" "$tmp/out.json" -- "$bin/csi-apd" --trajectories "$tmp/empty.npz" -o "$tmp/out.json"
run 2 "apd with a bad output name" - -- "$bin/csi-apd" --trajectories "$tmp/random.npz" -o "$tmp/a.txt"
finish
