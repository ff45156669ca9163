#!/usr/bin/env python3
"""The locomotion learning check's verdict from csi-match's JSON of a random-label rollout.

  check-locomotion.py coverage.json -o summary.json [--enforce] [--control]

Criteria (the issue "Locomotion learns"): commanded-skill accuracy >= 0.95; every skill >= 0.85
on its own row of the confusion; fewer than 5 % of trajectories fall; every skill's forward and
lateral root velocity and yaw rate within csi-match's tolerance of its references, and a
stationary skill's drift within its radius; every moving skill's gait as csi-match judges it
(joint swing at least 0.6 of its clips', cadence at most 1.5 times theirs: a shuffle fails).
Prints one line per criterion and per skill;
writes the summary; with --enforce exits 1 when a criterion fails (0 otherwise), 2 on bad input.

--control: the verdict of the control run instead (csi-train --blind_policy: the policy's skill
input zeroed, the issue's "at most chance accuracy"). A policy that cannot see the label does the
same whatever it is told, so with uniform labels each trajectory is matched to its own label with
probability 1/K (K skills) and the accuracy of N trajectories is Binomial(N, 1/K) / N. The control
passes when its accuracy is at most that distribution's 99th percentile: above it, the policy
learned the skills from something other than the label input (or the check is broken).
"""
import argparse
import json
import math
import os
import sys

# csi-train keeps its best checkpoint by the same thresholds (rl/training_eval.h kCheck*;
# tests/rl/training_eval_test fails when they differ).
ACCURACY, ROW, FALLS = 0.95, 0.85, 0.05
# The control's bound: the accuracy a label-blind policy exceeds in at most 1 % of rollouts.
CONTROL_QUANTILE = 0.99


def chance_bound(trajectories, skills, quantile=CONTROL_QUANTILE):
    """The smallest accuracy c/N with P(Binomial(N, 1/K) <= c) >= quantile."""
    p, total = 1.0 / skills, 0.0
    for c in range(trajectories + 1):
        total += math.comb(trajectories, c) * p**c * (1 - p) ** (trajectories - c)
        if total >= quantile:
            return c / trajectories
    return 1.0


def gait_passed(skill):
    """csi-match's gait tests of a skill (none for a stationary skill or with the tests off)."""
    return all(ok for k, ok in skill["motion_ok"].items() if k.startswith("gait"))


def rates_passed(skill):
    """Whether a skill moves at its references' rates (and drift), whatever its gait."""
    if gait_passed(skill):
        return skill["motion_passed"]
    return all(ok for k, ok in skill["motion_ok"].items() if not k.startswith("gait"))


def margin_text(margin, before=",", after=""):
    """' margin +0.12' for a csi-match margin, nothing for none (an older csi-match, a skill never commanded)."""
    return "" if margin is None else f"{before} margin {margin:+.2f}{after}"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("coverage")
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--enforce", action="store_true")
    parser.add_argument("--control", action="store_true",
                        help="judge a label-blind control run: passes at no more than chance accuracy")
    args = parser.parse_args()
    try:
        with open(args.coverage) as f:
            m = json.load(f)
        names, confusion, motion = m["label_names"], m["confusion"], m["motion"]
        trajectories = int(m["trajectories"])
        if trajectories < 1 or not names:
            raise ValueError(f"{trajectories} trajectories of {len(names)} skills")
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"check-locomotion: error: cannot read csi-match metrics from '{args.coverage}': {e}", file=sys.stderr)
        print("hint: give the coverage.json that csi-match wrote for a random-label rollout", file=sys.stderr)
        return 2
    skills = []
    for i, name in enumerate(names):
        s = motion["skills"][i]
        skills.append({"name": name, "matched": confusion[i][i], "row_passed": confusion[i][i] >= ROW,
                       "policy": s["policy"], "reference": s["reference"], "motion_ok": s["ok"],
                       "motion_passed": s["passed"], "drift_m": s["drift_m"], "fall_rate": s["fall_rate"],
                       "margin": s.get("margin"), "gait": s.get("gait")})
    criteria = {
        "accuracy": {"value": m["accuracy"], "threshold": ACCURACY, "passed": m["accuracy"] >= ACCURACY},
        "every_row": {"value": min(s["matched"] for s in skills), "threshold": ROW,
                      "passed": all(s["row_passed"] for s in skills)},
        "fall_rate": {"value": motion["fall_rate"], "threshold": FALLS, "passed": motion["fall_rate"] < FALLS},
        # margin: how far inside its tolerances the closest skill moves (csi-match's; 0 the edge)
        "motion": {"passed": all(rates_passed(s) for s in skills), "margin": motion.get("margin")},
        # csi-match's gait test of every moving skill (its --gait_amplitude, --gait_cadence)
        "gait": {"passed": all(gait_passed(s) for s in skills),
                 "amplitude": motion["tolerance"].get("gait_amplitude"),
                 "cadence": motion["tolerance"].get("gait_cadence")},
    }
    passed = all(c["passed"] for c in criteria.values())
    summary = {"coverage": os.path.abspath(args.coverage), "distance": m.get("distance", "?"), "passed": passed,
               "criteria": criteria, "skills": skills, "tolerance": motion["tolerance"]}
    if args.control:
        bound = chance_bound(trajectories, len(names))
        summary["control"] = {"accuracy": m["accuracy"], "chance": 1.0 / len(names), "bound": bound,
                              "quantile": CONTROL_QUANTILE, "trajectories": trajectories,
                              "passed": m["accuracy"] <= bound}
        summary["passed"] = passed = summary["control"]["passed"]
    tmp = args.output + ".tmp"
    with open(tmp, "w") as f:
        json.dump(summary, f, indent=2)
        f.write("\n")
    os.replace(tmp, args.output)
    print(f"accuracy {m['accuracy']:.3f} (>= {ACCURACY}), fall rate {motion['fall_rate']:.3f} (< {FALLS}), "
          f"{m.get('distance', '?')} distance")
    for s in skills:
        p, r = s["policy"], s["reference"]
        drift = "" if s["drift_m"] is None else f", drift {s['drift_m']:.2f} m"
        g = s["gait"]
        if g and g["amplitude"]["ratio"] is not None:
            drift += (f", swing x{g['amplitude']['ratio']:.2f} at {g['cycles_per_s']['policy']:.1f}"
                      f" ({g['cycles_per_s']['reference']:.1f}) /s")
        failed = [k for k, ok in s["motion_ok"].items() if not ok]
        if failed:
            drift += " [" + ", ".join(failed) + "]"
        print(f"  {s['name']:<16} matched {s['matched']:.2f}  forward {p['forward']:+.2f} ({r['forward']:+.2f})  "
              f"lateral {p['lateral']:+.2f} ({r['lateral']:+.2f})  yaw {p['yaw_rate']:+.2f} ({r['yaw_rate']:+.2f})"
              f"{drift}{margin_text(s['margin'])}  {'ok' if s['row_passed'] and s['motion_passed'] else 'FAIL'}")
    margin = motion.get("margin")
    if args.control:
        c = summary["control"]
        print(f"control (label input zeroed): accuracy {c['accuracy']:.3f}, chance {c['chance']:.3f}, at most "
              f"{c['bound']:.3f} for {trajectories} trajectories (p {c['quantile']}): "
              + ("passed" if passed else "FAILED: the policy tells the skills apart without their label"))
    else:
        print("learning check " + ("passed" if passed else "FAILED") + margin_text(margin, " (motion", ")"))
    return 1 if args.enforce and not passed else 0


if __name__ == "__main__":
    sys.exit(main())
