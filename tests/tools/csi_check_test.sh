#!/usr/bin/env bash
# csi-check on hand-built csi-match metrics: the check's verdict, the control's (--control: at
# most chance accuracy, Binomial(N, 1/K)'s 99th percentile), the verdict over seeds, bad input.
set -u
tool=$1
source "$(dirname "$0")/common.sh" csi-check

# metrics ACCURACY TRAJECTORIES ROW [SWING]: two skills that move as their references, ROW on the
# diagonal; SWING "shuffle": their rates pass and csi-match's gait test fails them
metrics() {
  /usr/bin/env python3 - "$1" "$2" "$3" "${4:-}" <<'PY'
import json, sys
accuracy, n, row = float(sys.argv[1]), int(sys.argv[2]), float(sys.argv[3])
shuffle = sys.argv[4] == "shuffle"
rates = {"forward": 0.5, "lateral": 0.0, "yaw_rate": 0.0}
skill = {"policy": rates, "reference": rates, "ok": {"forward": True, "gait_amplitude": not shuffle},
         "passed": not shuffle, "drift_m": None, "fall_rate": 0.0, "margin": 0.1,
         "gait": {"joint": "knee", "amplitude": {"policy": 0.1, "reference": 0.5, "ratio": 0.2 if shuffle else 1.0},
                  "cycles_per_s": {"policy": 2.0, "reference": 2.0, "ratio": 1.0}}}
print(json.dumps({"label_names": ["Walk", "Run"], "trajectories": n, "accuracy": accuracy,
                  "confusion": [[row, 1 - row], [1 - row, row]], "distance": "grouped",
                  "motion": {"skills": [skill, skill], "fall_rate": 0.0, "passed": True, "margin": 0.1,
                             "tolerance": {"relative": 0.25}}}))
PY
}

# verdict CODE DESCRIPTION -- command: a failed criterion (--enforce) is exit 1 and a line saying the check failed
verdict() {
  local want=$1 what=$2
  shift 3
  "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  local got=$?
  if [ "$got" -ne "$want" ]; then fail "$what: exit $got, expected $want"; cat "$tmp/stderr"; else echo "ok: $what (exit $got)"; fi
  [ "$want" -eq 1 ] && { grep -q "^csi-check: error: the .* failed" "$tmp/stderr" || fail "$what: no verdict line"; }
}

metrics 1.0 60 1.0 > "$tmp/learned.json"
metrics 0.5 60 0.5 > "$tmp/blind.json"
metrics 0.7 60 0.7 > "$tmp/above_chance.json"

run 0 "a learned policy passes the check" "$tmp/s1.json" -- "$tool" "$tmp/learned.json" -o "$tmp/s1.json" --enforce
verdict 1 "a blind policy fails the check" -- "$tool" "$tmp/blind.json" -o "$tmp/s2.json" --enforce
run 0 "a blind policy at chance passes the control" "$tmp/s3.json" -- "$tool" "$tmp/blind.json" -o "$tmp/s3.json" --enforce --control
# Two skills, 60 trajectories: the 99th percentile of Binomial(60, 1/2) is 39, 0.65.
/usr/bin/env python3 -c "import json,sys; c=json.load(open(sys.argv[1]))['control']
sys.exit(0 if abs(c['bound'] - 39 / 60) < 1e-9 and c['chance'] == 0.5 and c['passed'] else 1)" "$tmp/s3.json" ||
  fail "the control's bound is not Binomial(60, 1/2)'s 99th percentile (39 of 60)"
verdict 1 "a policy above chance fails the control" -- "$tool" "$tmp/above_chance.json" -o "$tmp/s4.json" --enforce --control
grep -q "FAILED: the policy tells the skills apart without their label" "$tmp/stdout" || fail "the control's failure says why"
run 0 "a learned policy fails the control without --enforce, exit 0" "$tmp/s5.json" -- "$tool" "$tmp/learned.json" -o "$tmp/s5.json" --control
/usr/bin/env python3 -c "import json,sys; sys.exit(1 if json.load(open(sys.argv[1]))['passed'] else 0)" "$tmp/s5.json" ||
  fail "a learned policy's control summary says passed"
# Metrics whose rate is a list where a number belongs (the value probe's finding): exit 4, no summary.
sed 's/"yaw_rate": \(-\?[0-9.e-]*\)/"yaw_rate": []/' "$tmp/learned.json" > "$tmp/list_rate.json"
grep -q '"yaw_rate": \[\]' "$tmp/list_rate.json" || fail "the rate damage did not apply"
run 4 "a rate that is a list" "$tmp/s10.json" -- "$tool" "$tmp/list_rate.json" -o "$tmp/s10.json"
# A shuffle at the references' rates: the motion criterion passes, the gait's fails the check.
metrics 1.0 60 1.0 shuffle > "$tmp/shuffle.json"
verdict 1 "a shuffle at the right rates fails the check by its gait" -- "$tool" "$tmp/shuffle.json" -o "$tmp/s9.json" --enforce
/usr/bin/env python3 -c "import json,sys; c=json.load(open(sys.argv[1]))['criteria']
sys.exit(0 if c['motion']['passed'] and not c['gait']['passed'] else 1)" "$tmp/s9.json" ||
  fail "the shuffle's summary does not pass the rates and fail the gait"
grep -q "gait_amplitude" "$tmp/stdout" || fail "the shuffle's line does not name the gait test it failed"
# Over seeds (--seeds): two of three passing pass the recipe, one does not; a
# seed without a summary (its run did not finish) counts as failed.
run 0 "two of three seeds pass the recipe" "$tmp/seeds1.json" -- "$tool" --seeds 1="$tmp/s1.json" 2="$tmp/s9.json" 3="$tmp/s1.json" -o "$tmp/seeds1.json" --enforce
/usr/bin/env python3 -c "import json,sys; s=json.load(open(sys.argv[1]))
ok = s['passed_count'] == 2 and s['of'] == 3 and s['required'] == 2 and [e['seed'] for e in s['seeds']] == [1, 2, 3]
ok = ok and s['seeds'][1]['criteria']['gait']['passed'] is False and s['skills'][0]['passed_seeds'] == 2
sys.exit(0 if ok else 1)" "$tmp/seeds1.json" || fail "seeds.json: $(cat "$tmp/seeds1.json")"
verdict 1 "one of three seeds fails the recipe" -- "$tool" --seeds 1="$tmp/s1.json" 2="$tmp/s9.json" 3="$tmp/no_such.json" -o "$tmp/seeds2.json" --enforce
grep -q "seed 3: FAILED no summary" "$tmp/stdout" || fail "check-seeds: a missing summary is not named: $(cat "$tmp/stdout")"
run 2 "a seed without its summary path" "$tmp/seeds3.json" -- "$tool" --seeds 1 -o "$tmp/seeds3.json"
echo '{"label_names": ["a"]}' > "$tmp/not_metrics.json"
run 4 "metrics without the confusion" "$tmp/s6.json" -- "$tool" "$tmp/not_metrics.json" -o "$tmp/s6.json"
metrics 0.0 0 1.0 > "$tmp/empty.json"
run 4 "metrics of no trajectory" "$tmp/s8.json" -- "$tool" "$tmp/empty.json" -o "$tmp/s8.json" --control
run 3 "a missing file" "$tmp/s7.json" -- "$tool" "$tmp/missing.json" -o "$tmp/s7.json" --control
# --falls (its counting: tests/eval/evaluate_test.cpp): a missing rollout, a file that is none, and with --seeds.
run 3 "a missing falls rollout" "$tmp/s11.json" -- "$tool" "$tmp/learned.json" --falls "$tmp/missing.npz" -o "$tmp/s11.json"
grep -q "missing.npz" "$tmp/stderr" || fail "the missing falls rollout is not named: $(cat "$tmp/stderr")"
run 4 "a falls rollout that is not an npz" "$tmp/s12.json" -- "$tool" "$tmp/learned.json" --falls "$tmp/learned.json" -o "$tmp/s12.json"
run 2 "--falls with --seeds" "$tmp/seeds4.json" -- "$tool" --seeds 1="$tmp/s1.json" --falls "$tmp/learned.json" -o "$tmp/seeds4.json"
finish
