#!/usr/bin/env bash
# The locomotion checks' pipelines at smoke scale (seconds of training, summary printed, not
# enforced): make learning-check-aliengo and learning-check-humanoid SCALE=smoke must label the
# third-party data, train, roll out, match, render and summarise every skill, and the AlienGo
# control (--blind_policy, judged by csi-check --control) likewise. Skips when
# ../shared/data is absent.
set -u
src=$1
build=$2
source "$(dirname "$0")/common.sh" make
cd "$src" || exit 1
if [ ! -d ../shared/data/reference/amp_for_hardware_aliengo ] || [ ! -d ../shared/data/mocap/cmu ]; then
  echo "skipped: ../shared/data (AMP_for_hardware's AlienGo motions, CMU mocap) is absent"
  exit 0
fi
# SEED=N reaches csi-train (a check of the recipe on another seed), the config's seed otherwise.
make --no-print-directory -n BUILD="$build" OUT="$tmp/plan" SEED=21 learning-check-humanoid-artifacts 2>/dev/null |
  grep -q 'csi-train .*--config data/train/check_humanoid.yaml --seed 21' || fail "SEED=21 does not reach csi-train"
make --no-print-directory -n BUILD="$build" OUT="$tmp/plan" learning-check-humanoid-artifacts 2>/dev/null |
  grep 'csi-train ' | grep -q -- '--seed' && fail "without SEED csi-train gets a --seed (the config's is meant)"
# SEEDS="a b" judges the recipe over seeds: each seed's check at one thread in its own directory,
# then csi-check --seeds over their summaries and one figure of their curves.
plan=$(make --no-print-directory -n BUILD="$build" OUT="$tmp/plan" SEEDS="5 6" learning-check-aliengo-artifacts 2>/dev/null)
for seed in 5 6; do
  grep -q "csi-train .*--config data/train/check_aliengo.yaml --seed $seed --threads 1" <<< "$plan" ||
    fail "SEEDS: seed $seed's run is not planned at one thread"
  grep -q "check_aliengo_seeds/seed_$seed/check_aliengo/summary.json" <<< "$plan" || fail "SEEDS: seed $seed's summary is not planned"
done
grep -q "csi-check --seeds 5=.*seed_5/check_aliengo/summary.json 6=.*seed_6/check_aliengo/summary.json -o .*/seeds.json --enforce" <<< "$plan" ||
  fail "SEEDS: csi-check --seeds is not run over both seeds' summaries"
grep -q "csi-curves .*seed_5/check_aliengo/csi/run .*seed_6/check_aliengo/csi/run -o .*check_aliengo_seeds/curves.png" <<< "$plan" ||
  fail "SEEDS: the seeds' curves are not drawn on one figure"
# The bit-exact replay of seed 32 trains on its frozen config, not the recipe's.
make --no-print-directory -n BUILD="$build" OUT="$tmp/plan" reproduce-humanoid-seed32 2>/dev/null |
  grep -q 'csi-train .*--config data/train/reproduce_humanoid_seed32.yaml' || fail "reproduce-humanoid-seed32 does not train its frozen config"
for name in aliengo humanoid; do
  before=$failures
  make --no-print-directory BUILD="$build" OUT="$tmp/out" SCALE=smoke "learning-check-$name-artifacts" > "$tmp/$name.log" 2>&1 ||
    { tail -20 "$tmp/$name.log"; fail "make learning-check-$name-artifacts SCALE=smoke"; continue; }
  dir=$tmp/out/check_$name
  for f in curves.png skills.mp4 switches.mp4 csi/rollout.mp4 report.md summary.json; do
    [ -s "$dir/$f" ] || fail "$name: no $f"
  done
  # The checks roll out the checkpoint the run's evaluation measured best.
  [ -s "$dir/csi/run/best.json" ] || fail "$name: the run kept no best checkpoint"
  /usr/bin/python3 -c "import json,sys,zipfile; m=json.loads(zipfile.ZipFile(sys.argv[1]).read('meta.json'));
sys.exit(0 if m['checkpoint'].endswith('/checkpoint_best.pt') else 1)" "$dir/csi/rollouts.npz" ||
    fail "$name: rollouts.npz is not of checkpoint_best.pt"
  skills=$(grep -o 'label: [^,}]*' "data/skills/check_$name.yaml" | sort -u | wc -l)
  got=$(/usr/bin/env python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['skills']))" "$dir/summary.json")
  [ "$got" -eq "$skills" ] || fail "$name: summary has $got skills, the manifest $skills"
  # Its falls are counted on the rollout of their own (csi/falls.npz), not the matched one.
  /usr/bin/python3 -c "import json,sys; f=json.load(open(sys.argv[1]))['criteria']['fall_rate']
sys.exit(0 if f['rollout'].endswith('/csi/falls.npz') and f['trajectories'] > 0 and 'matched_rollout' in f else 1)" "$dir/summary.json" ||
    fail "$name: the summary's falls are not falls.npz's"
  # The videos play every skill in turn, and every switch to the next that the switch rollouts
  # hold (by their labels; at smoke scale only some), not the first trajectory only: their
  # contact sheets hold a row of four 240x180 frames each.
  rows() { /usr/bin/python3 -c "import struct,sys; print(struct.unpack('>II', open(sys.argv[1], 'rb').read()[16:24])[1] // 180)" "$1"; }
  switches=$(/usr/bin/python3 -c "import io,sys,zipfile,numpy
labels = numpy.load(io.BytesIO(zipfile.ZipFile(sys.argv[1]).read('labels.npy')))
k = int(sys.argv[2])
print(sum(1 for a in range(k) if any(t[0] == a and t[-1] == (a + 1) % k for t in labels)))" "$dir/csi/switches.npz" "$skills")
  [ "$(rows "$dir/skills.png")" -eq "$skills" ] || fail "$name: skills.png has $(rows "$dir/skills.png") rows of frames, the manifest $skills skills"
  [ "$(rows "$dir/switches.png")" -eq "$switches" ] || fail "$name: switches.png has $(rows "$dir/switches.png") rows, expected $switches"
  [ "$failures" -eq "$before" ] && echo "ok: $name smoke pipeline ($got skills)"
done
# The control: the same pipeline with the policy's skill input zeroed, judged by --control.
before=$failures
make --no-print-directory BUILD="$build" OUT="$tmp/out" SCALE=smoke learning-check-aliengo-control-artifacts > "$tmp/control.log" 2>&1 ||
  { tail -20 "$tmp/control.log"; fail "make learning-check-aliengo-control-artifacts SCALE=smoke"; }
dir=$tmp/out/check_aliengo_control
for f in curves.png skills.mp4 report.md summary.json; do
  [ -s "$dir/$f" ] || fail "aliengo-control: no $f"
done
/usr/bin/python3 -c "import json,sys
s = json.load(open(sys.argv[1]))
sys.exit(0 if 'control' in s and s['control']['chance'] == 1 / 6 else 1)" "$dir/summary.json" ||
  fail "aliengo-control: the summary is not the control's verdict"
/usr/bin/python3 -c "import json,sys; sys.exit(0 if json.load(open(sys.argv[1]))['blind_policy'] else 1)" \
  "$dir/csi/run/checkpoint_best.pt.json" || fail "aliengo-control: the checkpoint is not of a blind policy"
[ "$failures" -eq "$before" ] && echo "ok: aliengo control smoke pipeline"
finish
