#!/usr/bin/env bash
# csi-train: a smoke training of every method on the demo dataset, and documented failures.
set -u
tool=$1
src=$2
label=$3
source "$(dirname "$0")/common.sh" csi-train
cd "$src" || exit 1
"$label" data/skills/demo_bruce.yaml -o "$tmp/demo.npz" --log_level quiet >/dev/null || fail "csi-label"
small=(--num_envs 8 --horizon 8 --minibatch_size 32 --discriminator_batch 64 --discriminator_updates 2
       --checkpoint_every 1 --threads 2 --log_level warning)
for method in csi baseline-i baseline-ii camp calm; do
  run 0 "smoke training: $method" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_$method" --method "$method" --iterations 2 "${small[@]}"
  [ -s "$tmp/run_$method/checkpoint_2.pt" ] && [ -s "$tmp/run_$method/checkpoint_2.pt.json" ] || fail "$method: no checkpoint"
  [ "$(wc -l < "$tmp/run_$method/log.csv")" -eq 3 ] || fail "$method: log.csv does not hold a header and 2 rows"
done
grep -q '"format": "checkpoint"' "$tmp/run_csi/checkpoint_2.pt.json" || fail "checkpoint sidecar lacks its header"
grep -q '"latent_size": 64' "$tmp/run_calm/checkpoint_2.pt.json" || fail "calm: the sidecar lacks the latent size"
# CALM's rollouts command a skill by encoding a window of one of its clips.
run 0 "calm rollout with switches" - -- "$(dirname "$tool")/csi-rollout" --checkpoint "$tmp/run_calm/checkpoint_2.pt" \
  --dataset "$tmp/demo.npz" -o "$tmp/calm_switch.npz" --num_trajectories 12 --steps 20 --schedule switch
# --resume continues from the latest checkpoint: rows 3..4 follow rows 1..2, counters carry on.
run 0 "resume to 4 iterations" - -- "$tool" "${small[@]}" --iterations 4 --dataset "$tmp/demo.npz" -o "$tmp/run_csi" --resume
grep -q "optimiser" "$tmp/stderr" && fail "resume: the Adam states did not come back"
[ -s "$tmp/run_csi/checkpoint_4.pt" ] || fail "resume: no checkpoint_4.pt"
[ -s "$tmp/run_csi/config_resume_2.json" ] || fail "resume: its invocation was not recorded"
[ "$(cut -d, -f1 "$tmp/run_csi/log.csv" | tr '\n' ' ')" = "iteration 1 2 3 4 " ] || fail "resume: log.csv rows are not 1..4"
steps2=$(sed -n 's/.*"env_steps": \([0-9]*\).*/\1/p' "$tmp/run_csi/checkpoint_2.pt.json")
steps4=$(sed -n 's/.*"env_steps": \([0-9]*\).*/\1/p' "$tmp/run_csi/checkpoint_4.pt.json")
[ "$steps4" -eq $((2 * steps2)) ] || fail "resume: env_steps $steps4 after 4 iterations, $steps2 after 2"
# Beside the latest checkpoint lies its training state (environments, RNGs, replay); older ones go.
[ -s "$tmp/run_csi/checkpoint_4.state.pt" ] || fail "resume: no checkpoint_4.state.pt"
[ -e "$tmp/run_csi/checkpoint_2.state.pt" ] && fail "resume: the older training state was kept"
grep -q "resuming approximately" "$tmp/stderr" && fail "resume: did not continue from the training state"
run 2 "resume a finished run" - -- "$tool" "${small[@]}" --iterations 4 --dataset "$tmp/demo.npz" -o "$tmp/run_csi" --resume
run 2 "resume with another method" - -- "$tool" "${small[@]}" --iterations 6 --method camp --dataset "$tmp/demo.npz" -o "$tmp/run_csi" --resume
run 2 "resume a missing run" - -- "$tool" "${small[@]}" --dataset "$tmp/demo.npz" -o "$tmp/run_none" --resume
# A damaged training state stops the resume (exit 4) and names the file; nothing is overwritten.
echo "damaged" > "$tmp/run_csi/checkpoint_4.state.pt"
run 4 "resume from a damaged training state" - -- "$tool" "${small[@]}" --iterations 6 --dataset "$tmp/demo.npz" -o "$tmp/run_csi" --resume
grep -q "checkpoint_4.state.pt" "$tmp/stderr" || fail "damaged state: the error does not name the file"
[ -e "$tmp/run_csi/checkpoint_6.pt" ] && fail "damaged state: the run went on"
rm "$tmp/run_csi/checkpoint_4.state.pt"
run 0 "resume without a training state" - -- "$tool" "${small[@]}" --iterations 6 --dataset "$tmp/demo.npz" -o "$tmp/run_csi" --resume
grep -q "resuming approximately" "$tmp/stderr" || fail "no state: no warning that the continuation is approximate"
run 2 "unknown method" "$tmp/run_x" -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_x" --method gail "${small[@]}"
run 2 "existing run directory" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_csi" "${small[@]}"
run 3 "missing dataset" "$tmp/run_y" -- "$tool" --dataset "$tmp/none.npz" -o "$tmp/run_y" "${small[@]}"
echo "not an npz" > "$tmp/bad.npz"
run 4 "corrupt dataset" "$tmp/run_z" -- "$tool" --dataset "$tmp/bad.npz" -o "$tmp/run_z" "${small[@]}"
finish
