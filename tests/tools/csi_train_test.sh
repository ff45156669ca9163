#!/usr/bin/env bash
# csi-train: a smoke training of every method on the demo dataset, and documented failures.
set -u
tool=$1
src=$2
label=$3
python=${4:-python3}
source "$(dirname "$0")/common.sh" csi-train
cd "$src" || exit 1
"$label" data/skills/demo_bruce.yaml -o "$tmp/demo.npz" --log_level quiet >/dev/null || fail "csi-label"
base=(--num_envs 8 --horizon 8 --minibatch_size 32 --discriminator_batch 64 --discriminator_updates 2
      --threads 2 --log_level warning)
small=("${base[@]}" --checkpoint_every 1)
for method in csi baseline-i baseline-ii camp calm; do
  run 0 "smoke training: $method" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_$method" --method "$method" --iterations 2 "${small[@]}"
  [ -s "$tmp/run_$method/checkpoint_2.pt" ] && [ -s "$tmp/run_$method/checkpoint_2.pt.json" ] || fail "$method: no checkpoint"
  [ "$(wc -l < "$tmp/run_$method/log.csv")" -eq 3 ] || fail "$method: log.csv does not hold a header and 2 rows"
done
grep -q '"format": "checkpoint"' "$tmp/run_csi/checkpoint_2.pt.json" || fail "checkpoint sidecar lacks its header"
grep -q '"latent_size": 64' "$tmp/run_calm/checkpoint_2.pt.json" || fail "calm: the sidecar lacks the latent size"
# The options recorded are the ones used: CALM's own table where the command line left them
# (its learning rate and discount), the command line's value where it gave one (the minibatch).
grep -q '"learning_rate": 2e-05' "$tmp/run_calm/config.json" && grep -q '"gamma": 0.99' "$tmp/run_calm/config.json" &&
  grep -q '"minibatch_size": 32' "$tmp/run_calm/config.json" || fail "calm: config.json does not record the options used"
grep -q '"learning_rate": 5e-05' "$tmp/run_csi/config.json" || fail "csi: config.json lost the default learning rate"
# csi-inspect reads a checkpoint through its sidecar and validates it as every reader does.
inspect="$(dirname "$tool")/csi-inspect"
run 0 "csi-inspect --validate a checkpoint" - -- "$inspect" --validate "$tmp/run_calm/checkpoint_2.pt"
grep -q "method calm  robot bruce  iteration 2" "$tmp/stdout" && grep -q "^valid" "$tmp/stdout" ||
  fail "csi-inspect: no checkpoint summary: $(head -3 "$tmp/stdout")"
# --validate reads the .pt itself: a truncated archive beside a sound sidecar is refused.
cp "$tmp/run_calm/checkpoint_2.pt.json" "$tmp/cut.pt.json"
head -c 4000 "$tmp/run_calm/checkpoint_2.pt" > "$tmp/cut.pt"
"$inspect" --validate "$tmp/cut.pt" > /dev/null 2> "$tmp/stderr"
[ $? -eq 4 ] && grep -q "^csi-inspect: error: .*cut.pt: cannot read the checkpoint archive" "$tmp/stderr" ||
  fail "csi-inspect: a truncated .pt with a sound sidecar was called valid: $(cat "$tmp/stderr")"
sed 's/"observation_size": [0-9]*/"observation_size": 0/' "$tmp/run_csi/checkpoint_2.pt.json" > "$tmp/damaged.pt.json"
cp "$tmp/run_csi/checkpoint_2.pt" "$tmp/damaged.pt"
"$inspect" --validate "$tmp/damaged.pt.json" > /dev/null 2> "$tmp/stderr"
[ $? -eq 4 ] && grep -q "^csi-inspect: error: .*damaged.pt.json: observation_size 0 is not positive" "$tmp/stderr" ||
  fail "csi-inspect: a damaged sidecar was not refused by name: $(cat "$tmp/stderr")"
"$(dirname "$tool")/csi-rollout" --checkpoint "$tmp/damaged.pt" --dataset "$tmp/demo.npz" -o "$tmp/damaged.npz" \
  --num_trajectories 1 --steps 2 > /dev/null 2> "$tmp/stderr"
[ $? -eq 4 ] && grep -q "observation_size 0 is not positive" "$tmp/stderr" && [ ! -e "$tmp/damaged.npz" ] ||
  fail "csi-rollout: a damaged sidecar was not refused by name: $(cat "$tmp/stderr")"
# CALM's rollouts command a skill by encoding a window of one of its clips.
run 0 "calm rollout with switches" - -- "$(dirname "$tool")/csi-rollout" --checkpoint "$tmp/run_calm/checkpoint_2.pt" \
  --dataset "$tmp/demo.npz" -o "$tmp/calm_switch.npz" --num_trajectories 12 --steps 20 --schedule switch
# A discriminator over windows of 4 states: the sidecar records it, rollouts load the checkpoint.
run 0 "smoke training: --discriminator_states 4" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_window" --iterations 2 --discriminator_states 4 "${small[@]}"
grep -q '"discriminator_states": 4' "$tmp/run_window/checkpoint_2.pt.json" || fail "window: the sidecar lacks discriminator_states"
run 0 "rollout of a window run" - -- "$(dirname "$tool")/csi-rollout" --checkpoint "$tmp/run_window/checkpoint_2.pt" \
  --dataset "$tmp/demo.npz" -o "$tmp/window.npz" --num_trajectories 2 --steps 5
# The tracking warm start: its reward and weight are logged, and the weight fades as asked.
run 0 "smoke training: --w_tracking 0.5" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_track" --iterations 2 --w_tracking 0.5 --tracking_fade_start 1 --tracking_fade_iterations 4 "${small[@]}"
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
         { r = $col["reward_tracking"]; w = $col["w_tracking"]
           if (!(r > 0 && r <= 1)) bad = "reward_tracking " r
           if (NR == 2 && w != 0.5 || NR == 3 && w != 0.375) bad = "w_tracking " w " in row " NR - 1 }
         END { if (bad) { print bad; exit 1 } }' "$tmp/run_track/log.csv" > "$tmp/stdout" ||
  fail "tracking: log.csv $(cat "$tmp/stdout")"
# The lineage's levers: windows from the clip an episode starts in, a floored action noise, and
# the early end of an episode whose style reward stays low: with a threshold no step reaches,
# every episode ends after its second step (its length in log.csv), and the run resumes exactly,
# starts where episodes fall (ours) among them.
lever=(--discriminator_states 3 --discriminator_history reference --action_std_floor 0.5
       --style_termination_steps 2 --style_termination_reward 1e9 --fall_start_share 0.5)
run 0 "smoke training: the discriminator lineage's levers" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_lever" --iterations 2 "${lever[@]}" "${small[@]}"
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
         { if (!($col["episode_length"] <= 2)) bad = "episode_length " $col["episode_length"]
           if (!($col["action_std"] >= 0.5)) bad = bad " action_std " $col["action_std"] }
         END { if (bad) { print bad; exit 1 } }' "$tmp/run_lever/log.csv" > "$tmp/stdout" ||
  fail "levers: log.csv $(cat "$tmp/stdout")"
run 0 "resume with the levers" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_lever" --iterations 3 "${lever[@]}" "${small[@]}" --resume
grep -q "resuming approximately" "$tmp/stderr" && fail "levers: the resume was not exact: $(cat "$tmp/stderr")"
# Domain randomisation: recorded in the checkpoint header, and a resume stays exact.
dr=(--dr_friction 0.5 1.25 --dr_gain_scale 0.9 1.1 --dr_motor_strength 0.9 1.1 --dr_mass_scale 0.9 1.1 --dr_com_offset 0.03 --dr_max_delay_steps 2
    --dr_push_interval_s 0.1 --dr_push_velocity 0.5 --dr_observation_noise joint_velocities=1.5 projected_gravity=0.05)
run 0 "smoke training: domain randomisation" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_dr" --iterations 2 "${dr[@]}" "${small[@]}"
/usr/bin/python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['env']['randomization']; assert r['friction'] == [0.5, 1.25] and r['max_delay_steps'] == 2 and r['observation_noise'] == {'joint_velocities': 1.5, 'projected_gravity': 0.05}, r" \
  "$tmp/run_dr/checkpoint_2.pt.json" || fail "the header does not record the randomisation"
run 0 "resume with domain randomisation" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_dr" --iterations 3 "${dr[@]}" "${small[@]}" --resume
grep -q "resuming approximately" "$tmp/stderr" && fail "domain randomisation: the resume was not exact"
# Rollouts run the nominal world: the randomised checkpoint rolls out as it does with its
# header's randomisation removed.
cp "$tmp/run_dr/checkpoint_3.pt" "$tmp/nominal.pt"
/usr/bin/python3 -c "import json,sys; h=json.load(open(sys.argv[1])); del h['env']['randomization']; json.dump(h, open(sys.argv[2], 'w'))" \
  "$tmp/run_dr/checkpoint_3.pt.json" "$tmp/nominal.pt.json"
for ck in run_dr/checkpoint_3 nominal; do
  "$(dirname "$tool")/csi-rollout" --checkpoint "$tmp/$ck.pt" --dataset "$tmp/demo.npz" -o "$tmp/$(basename $ck)_rollout.npz" --num_trajectories 4 \
    --steps 30 --log_level quiet >/dev/null 2>"$tmp/stderr" || fail "rollout of $ck: $(cat "$tmp/stderr")"
done
/usr/bin/python3 -c "import numpy as np,sys; a,b=np.load(sys.argv[1]),np.load(sys.argv[2]); assert np.array_equal(a['states'], b['states'])" \
  "$tmp/checkpoint_3_rollout.npz" "$tmp/nominal_rollout.npz" || fail "a rollout of a randomised checkpoint is randomised"
run 2 "noise on an unknown observation field" "$tmp/run_bad" -- "$tool" "${small[@]}" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" --dr_observation_noise joint_speed=1
grep -q "'joint_speed'" "$tmp/stderr" || fail "the error does not name the field"
run 2 "a reversed friction range" "$tmp/run_bad" -- "$tool" "${small[@]}" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" --dr_friction 1.2 0.4
run 2 "noise without a scale" "$tmp/run_bad" -- "$tool" "${small[@]}" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" --dr_observation_noise joint_velocities
run 2 "a fixed and a floored action noise" "$tmp/run_bad" -- "$tool" "${small[@]}" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" --action_std_fixed 0.1 --action_std_floor 0.1
run 2 "an unknown --discriminator_history" "$tmp/run_bad" -- "$tool" "${small[@]}" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" --discriminator_history clip
grep -q "'clip'" "$tmp/stderr" || fail "--discriminator_history clip: the error does not name the value"
run 2 "windows longer than a skill's clips" "$tmp/run_long" -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_long" --iterations 1 --discriminator_states 600 "${small[@]}"
grep -q "lower --discriminator_states" "$tmp/stderr" || fail "long windows: no hint: $(cat "$tmp/stderr")"
run 2 "weighted skill draws for CALM" "$tmp/run_bad" -- "$tool" "${small[@]}" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" --method calm --adjust_ratio 0.5
run 2 "a weight decay for Baseline-II" "$tmp/run_bad" -- "$tool" "${small[@]}" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" --method baseline-ii --w_weight_decay 1e-3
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
grep -q "a csi model, this run trains camp" "$tmp/stderr" || fail "resume with another method: the error does not name both: $(cat "$tmp/stderr")"
run 2 "resume with another --discriminator_states" - -- "$tool" "${small[@]}" --iterations 6 --discriminator_states 3 --dataset "$tmp/demo.npz" -o "$tmp/run_csi" --resume
grep -q "windows, this run 3" "$tmp/stderr" || fail "resume with another --discriminator_states: the error does not name both: $(cat "$tmp/stderr")"
run 2 "resume a missing run" - -- "$tool" "${small[@]}" --dataset "$tmp/demo.npz" -o "$tmp/run_none" --resume
# Fine-tuning (--init): a model of three skills goes on with a fourth added (its skills found by
# name); the header records where it began. A model that does not fit is a usage error.
sed -e '/label: Turn Left in Place/d' -e '/name: turn,/d' -e "s#\.\./#$src/data/#g" data/skills/demo_bruce.yaml > "$tmp/three.yaml"
"$label" "$tmp/three.yaml" -o "$tmp/three.npz" --log_level quiet >/dev/null || fail "csi-label three skills"
run 0 "a model of three skills" - -- "$tool" --dataset "$tmp/three.npz" -o "$tmp/run_three" --iterations 2 "${small[@]}"
run 0 "fine-tune it with a fourth skill" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_four" --iterations 1 \
  --init "$tmp/run_three/checkpoint_2.pt" "${small[@]}"
"$python" - "$tmp/run_four/checkpoint_1.pt.json" <<'PY' || fail "--init: the header does not record the model it began from"
import json, sys
h = json.load(open(sys.argv[1]))
assert len(h["label_names"]) == 4 and len(h["init"]["label_names"]) == 3, h["label_names"]
assert h["init"]["checkpoint"].endswith("run_three/checkpoint_2.pt") and h["init"]["env_steps"] > 0, h["init"]
assert h["env_steps"] < h["init"]["env_steps"], "the fine-tuning run's own steps count from zero"
assert list(h["init"]["started_as"]) == ["Turn Left in Place"], h["init"]  # --init_new_skills nearest
assert h["init"]["started_as"]["Turn Left in Place"] in h["init"]["label_names"], h["init"]
PY
run 0 "fine-tune with the new skill fresh" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_fresh" --iterations 1 \
  --init "$tmp/run_three/checkpoint_2.pt" --init_new_skills fresh "${small[@]}"
grep -q '"started_as": {}' "$tmp/run_fresh/checkpoint_1.pt.json" || fail "--init_new_skills fresh: a new skill started as an old one"
run 2 "an unknown --init_new_skills" "$tmp/run_bad" -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" \
  --init "$tmp/run_three/checkpoint_2.pt" --init_new_skills copy "${small[@]}"
run 0 "resume the fine-tuning run" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_four" --iterations 2 \
  --init "$tmp/run_three/checkpoint_2.pt" "${small[@]}" --resume
grep -q '"init"' "$tmp/run_four/checkpoint_2.pt.json" || fail "--init: a resumed fine-tuning run forgot where it began"
run 2 "--init a model whose skill the dataset lacks" "$tmp/run_bad" -- "$tool" --dataset "$tmp/three.npz" -o "$tmp/run_bad" \
  --init "$tmp/run_csi/checkpoint_2.pt" "${small[@]}"
grep -q "Turn Left in Place" "$tmp/stderr" || fail "--init: the missing skill is not named: $(cat "$tmp/stderr")"
run 2 "--init a model of other windows" "$tmp/run_bad" -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" \
  --init "$tmp/run_window/checkpoint_2.pt" "${small[@]}"
run 2 "--init another method's model" "$tmp/run_bad" -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" \
  --init "$tmp/run_camp/checkpoint_2.pt" "${small[@]}"
run 2 "--init for CALM" "$tmp/run_bad" -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" --method calm \
  --init "$tmp/run_csi/checkpoint_2.pt" "${small[@]}"
run 3 "--init a missing model" "$tmp/run_bad" -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" --init "$tmp/none.pt" "${small[@]}"
# An option out of its range: exit 2, the error names the option and the value it got.
for bad in "--desired_kl -1" "--desired_kl_start -3" "--entropy_coefficient -0.1" "--gamma 1.5" "--epochs 0" "--reference_start_probability 2" "--matched_start_probability 1.5" "--discriminator_states 1" "--w_weight_decay -1" "--adjust_ratio 1.5" "--skill_velocity_width 0" "--skill_velocity_yaw_width 0" "--w_tracking -1" "--tracking_fade_iterations -5" "--skill_velocity_floor 0.5" "--skill_velocity_floor_start -1" "--action_std_fixed -1" "--action_std_floor 11" "--style_termination_steps -1" "--fall_start_share 1.5" "--fall_start_bin_s 0" "--max_episode_steps -1" "--action_scale 1000" "--gain_scale 0"; do
  run 2 "$bad" "$tmp/run_bad" -- "$tool" "${small[@]}" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" $bad
  grep -qF -- "$bad " "$tmp/stderr" || fail "$bad: the error does not name the value: $(cat "$tmp/stderr")"
done
# Sizes bounded before anything is allocated (the options `small` sets, so given alone).
for bad in "--num_envs 1000000000" "--threads 1000000000" "--discriminator_batch 1000000000" "--discriminator_updates 0"; do
  run 2 "$bad" "$tmp/run_bad" -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" --log_level warning $bad
  grep -qF -- "$bad " "$tmp/stderr" || fail "$bad: the error does not name the value: $(cat "$tmp/stderr")"
done
# A replay that the machine cannot hold is refused with the figure before it is allocated.
run 2 "--replay_size 1e9 of 25-state windows" "$tmp/run_bad" -- "$tool" "${small[@]}" --dataset "$tmp/demo.npz" -o "$tmp/run_bad" --replay_size 1000000000 --discriminator_states 25
grep -q "needs .* GB; this machine has .* GB" "$tmp/stderr" || fail "a replay over the memory does not say so: $(cat "$tmp/stderr")"
# A run begun by an older csi-train (log.csv without the last column) resumes: the new header,
# the old rows padded, and csi-curves plots it.
cp -r "$tmp/run_csi" "$tmp/run_old"
awk -F, -v OFS=, '{NF--; print}' "$tmp/run_csi/log.csv" > "$tmp/run_old/log.csv"
run 0 "resume a run with an older log.csv" - -- "$tool" "${small[@]}" --iterations 5 --dataset "$tmp/demo.npz" -o "$tmp/run_old" --resume
[ "$(head -1 "$tmp/run_old/log.csv")" = "$(head -1 "$tmp/run_csi/log.csv")" ] || fail "older log.csv: the header was not brought up to date"
awk -F, 'NR > 1 && NF != n { bad = 1 } NR == 1 { n = NF } END { exit bad }' "$tmp/run_old/log.csv" || fail "older log.csv: rows of unequal length"
tool_name=csi-curves
run 0 "curves of the resumed older run" - -- "$(dirname "$tool")/csi-curves" "$tmp/run_old" -o "$tmp/old_curves.png"
# Several runs on one figure (a check's seeds, an ablation): a panel per measure, a series per run.
run 0 "curves of three runs compared" - -- "$(dirname "$tool")/csi-curves" "$tmp/run_csi" "$tmp/run_calm" "$tmp/run_camp" -o "$tmp/compare.png"
[ -s "$tmp/compare.png" ] || fail "csi-curves wrote no comparison"
run 0 "curves of two runs named by --labels" - -- "$(dirname "$tool")/csi-curves" "$tmp/run_csi" "$tmp/run_calm" --labels "CSI" "CALM" -o "$tmp/labelled.png"
run 2 "more --labels than runs" "$tmp/labelled2.png" -- "$(dirname "$tool")/csi-curves" "$tmp/run_csi" "$tmp/run_calm" --labels a b c -o "$tmp/labelled2.png"
run 3 "a comparison with a run that is not one" "$tmp/compare2.png" -- "$(dirname "$tool")/csi-curves" "$tmp/run_csi" "$tmp/nowhere" -o "$tmp/compare2.png"
tool_name=csi-train
sed -i '1s/^iteration,env_steps/iteration,steps/' "$tmp/run_old/log.csv"
run 4 "resume a run whose log.csv has other columns" - -- "$tool" "${small[@]}" --iterations 6 --dataset "$tmp/demo.npz" -o "$tmp/run_old" --resume
# A damaged training state stops the resume (exit 4) and names the file; nothing is overwritten.
echo "damaged" > "$tmp/run_csi/checkpoint_4.state.pt"
run 4 "resume from a damaged training state" - -- "$tool" "${small[@]}" --iterations 6 --dataset "$tmp/demo.npz" -o "$tmp/run_csi" --resume
grep -q "checkpoint_4.state.pt" "$tmp/stderr" || fail "damaged state: the error does not name the file"
[ -e "$tmp/run_csi/checkpoint_6.pt" ] && fail "damaged state: the run went on"
rm "$tmp/run_csi/checkpoint_4.state.pt"
run 0 "resume without a training state" - -- "$tool" "${small[@]}" --iterations 6 --dataset "$tmp/demo.npz" -o "$tmp/run_csi" --resume
grep -q "resuming approximately" "$tmp/stderr" || fail "no state: no warning that the continuation is approximate"
# SIGINT: a checkpoint of the last finished iteration, exit 130, and the run resumes from it.
rows() { [ -f "$1/log.csv" ] && echo $(($(wc -l < "$1/log.csv") - 1)) || echo 0; }
wait_rows() {  # DIR N PID: until log.csv holds N rows (at most 120 s, while PID lives)
  for _ in $(seq 1200); do
    [ "$(rows "$1")" -ge "$2" ] && return 0
    kill -0 "$3" 2>/dev/null || break
    sleep 0.1
  done
  fail "no $2 log rows in $1"
}
long=("$tool" "${base[@]}" --iterations 100000 --dataset "$tmp/demo.npz")
"${long[@]}" -o "$tmp/run_int" --checkpoint_every 1000 >/dev/null 2>"$tmp/int.log" &
pid=$!
wait_rows "$tmp/run_int" 2 $pid
kill -INT $pid
wait $pid
code=$?
[ $code -eq 130 ] && echo "ok: SIGINT (exit 130)" || { fail "SIGINT: exit $code, expected 130"; cat "$tmp/int.log"; }
done_int=$(rows "$tmp/run_int")
[ -s "$tmp/run_int/checkpoint_$done_int.pt" ] || fail "SIGINT: no checkpoint_$done_int.pt for its $done_int logged iterations"
[ -s "$tmp/run_int/checkpoint_$done_int.state.pt" ] || fail "SIGINT: no training state beside its checkpoint"
run 0 "resume after SIGINT" - -- "$tool" "${small[@]}" --iterations $((done_int + 1)) --dataset "$tmp/demo.npz" -o "$tmp/run_int" --resume
grep -q "resuming approximately" "$tmp/stderr" && fail "resume after SIGINT: not exact"
# SIGKILL: no checkpoint is written at the kill, and resume loses at most one checkpoint interval.
"${long[@]}" -o "$tmp/run_kill" --checkpoint_every 2 >/dev/null 2>&1 &
pid=$!
wait_rows "$tmp/run_kill" 5 $pid
kill -KILL $pid
wait $pid 2>/dev/null
logged=$(rows "$tmp/run_kill")
latest=$(ls "$tmp/run_kill" | sed -n 's/^checkpoint_\([0-9]*\)\.pt$/\1/p' | sort -n | tail -1)
[ -n "$latest" ] && [ "$latest" -ge $((logged - 2)) ] || fail "SIGKILL: latest checkpoint ${latest:-none} after $logged iterations (interval 2)"
run 0 "resume after SIGKILL" - -- "$tool" "${small[@]}" --iterations $((logged + 1)) --dataset "$tmp/demo.npz" -o "$tmp/run_kill" --resume
grep -q "resuming approximately" "$tmp/stderr" && fail "resume after SIGKILL: not exact"
[ "$(rows "$tmp/run_kill")" -eq $((logged + 1)) ] || fail "resume after SIGKILL: log.csv holds $(rows "$tmp/run_kill") rows, expected $((logged + 1))"
# Numerical health: a NaN (the CSI_INJECT_NAN test hook) stops training with exit 5, naming the
# term and the iteration; the run keeps only what came before (its last good checkpoint), and
# --resume goes on from there.
for term in observation reward_style reward_torque policy_loss policy_gradient discriminator_loss; do
  export CSI_INJECT_NAN="$term@2"
  run 5 "NaN in $term" - -- "$tool" "${small[@]}" --iterations 3 --dataset "$tmp/demo.npz" -o "$tmp/run_nan_$term"
  unset CSI_INJECT_NAN
  grep -qF "iteration 2: $term is not finite" "$tmp/stderr" || fail "NaN in $term: the error does not name it: $(cat "$tmp/stderr")"
  grep -qF "checkpoint_1.pt" "$tmp/stderr" || fail "NaN in $term: the hint does not name the last good checkpoint"
  [ "$(rows "$tmp/run_nan_$term")" -eq 1 ] || fail "NaN in $term: log.csv holds $(rows "$tmp/run_nan_$term") rows, expected 1"
  [ -e "$tmp/run_nan_$term/checkpoint_2.pt" ] && fail "NaN in $term: the bad iteration was checkpointed"
done
# A run that fails before its first checkpoint leaves no run directory behind.
export CSI_INJECT_NAN="reward_style@1"
run 5 "NaN before the first checkpoint" "$tmp/run_nan_first" -- "$tool" "${small[@]}" --iterations 3 --dataset "$tmp/demo.npz" -o "$tmp/run_nan_first"
unset CSI_INJECT_NAN
run 0 "resume after a NaN" - -- "$tool" "${small[@]}" --iterations 3 --dataset "$tmp/demo.npz" -o "$tmp/run_nan_reward_style" --resume
[ "$(rows "$tmp/run_nan_reward_style")" -eq 3 ] || fail "resume after a NaN: log.csv does not hold 3 rows"
export CSI_INJECT_NAN=reward_style
run 2 "malformed CSI_INJECT_NAN" "$tmp/run_nan_bad" -- "$tool" "${small[@]}" --dataset "$tmp/demo.npz" -o "$tmp/run_nan_bad"
unset CSI_INJECT_NAN
run 2 "unknown method" "$tmp/run_x" -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_x" --method gail "${small[@]}"
run 2 "existing run directory" - -- "$tool" --dataset "$tmp/demo.npz" -o "$tmp/run_csi" "${small[@]}"
run 3 "missing dataset" "$tmp/run_y" -- "$tool" --dataset "$tmp/none.npz" -o "$tmp/run_y" "${small[@]}"
echo "not an npz" > "$tmp/bad.npz"
run 4 "corrupt dataset" "$tmp/run_z" -- "$tool" --dataset "$tmp/bad.npz" -o "$tmp/run_z" "${small[@]}"
finish
