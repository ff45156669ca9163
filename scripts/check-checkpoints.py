#!/usr/bin/env python3
"""The locomotion check of every checkpoint of a run, as one table.

  check-checkpoints.py RUN_DIR --dataset DATASET -o OUT_DIR [--from I] [--every K]
                       [--trajectories 60] [--steps 200] [--seed 1] [--bin build/bin]

For each checkpoint_N.pt of the run (N from --from on, every --every iterations), the check's
own protocol: csi-rollout (uniform random labels, mean actions, --trajectories x --steps,
rollout --seed), csi-match and csi-check, into OUT_DIR/N/{rollouts.npz,
coverage.json, summary.json}; then OUT_DIR/checks.md (a markdown table: accuracy, falls, skills
passing, csi-match's motion margin, each skill's rates against its references, failing ones in
bold) and OUT_DIR/checks.json (the same, per checkpoint). A checkpoint whose summary.json is
already there is not rolled out again, so a second call after more training checks only the
new ones. The rollouts are deleted once measured unless --keep_rollouts.

Exit codes: 0 done (whether or not a checkpoint passes); 2 bad arguments or no checkpoint to
check; 3 a tool failed (its message is printed, OUT_DIR keeps the checkpoints checked before).
"""
import argparse
import json
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def fail(code, message, hint):
    print(f"check-checkpoints: error: {message}", file=sys.stderr)
    print(f"hint: {hint}", file=sys.stderr)
    return code


def checkpoints(run_dir, first, every):
    found = []
    for name in os.listdir(run_dir):
        m = re.fullmatch(r"checkpoint_(\d+)\.pt", name)
        if m and int(m.group(1)) >= first and int(m.group(1)) % every == 0:
            found.append(int(m.group(1)))
    return sorted(found)


def run(command):
    result = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if result.returncode != 0:
        raise RuntimeError(f"{os.path.basename(command[0])} exited {result.returncode}: "
                           f"{result.stderr.strip().splitlines()[-1] if result.stderr.strip() else ''}")


def check_one(args, iteration, out):
    os.makedirs(out, exist_ok=True)
    rollouts, coverage, summary = (os.path.join(out, f) for f in ("rollouts.npz", "coverage.json", "summary.json"))
    run([os.path.join(args.bin, "csi-rollout"), "--checkpoint", os.path.join(args.run_dir, f"checkpoint_{iteration}.pt"),
         "--dataset", args.dataset, "-o", rollouts, "--num_trajectories", str(args.trajectories),
         "--steps", str(args.steps), "--seed", str(args.seed), "--log_level", "warning"])
    run([os.path.join(args.bin, "csi-match"), "--trajectories", rollouts, "--dataset", args.dataset, "-o", coverage,
         "--log_level", "warning"])
    run([os.path.join(args.bin, "csi-check"), coverage, "-o", summary, "--log_level", "warning"])
    if not args.keep_rollouts:
        os.remove(rollouts)


def row_of(iteration, summary, sidecar):
    c = summary["criteria"]
    skills = summary["skills"]
    passing = [s["row_passed"] and s["motion_passed"] for s in skills]
    return {"iteration": iteration, "passed": summary["passed"], "accuracy": c["accuracy"]["value"],
            "fall_rate": c["fall_rate"]["value"], "skills_passing": sum(passing), "skills": len(skills),
            "margin": c["motion"].get("margin"), "env_steps": sidecar.get("env_steps"),
            "failing": [s["name"] for s, ok in zip(skills, passing) if not ok],
            "accuracy_passed": c["accuracy"]["passed"], "falls_passed": c["fall_rate"]["passed"],
            "rates": [{"name": s["name"], "policy": s["policy"], "reference": s["reference"], "ok": s["motion_ok"],
                       "matched": s["matched"], "row_passed": s["row_passed"], "drift_m": s["drift_m"]}
                      for s in skills]}


def cell(rate):
    """A skill's rates, the failing ones in bold: 'fwd +0.58, yaw -0.02' (its main direction and yaw, and any
    other rate that fails)."""
    p, ok = rate["policy"], rate["ok"]
    ref = rate["reference"]
    main = "forward" if abs(ref["forward"]) >= abs(ref["lateral"]) else "lateral"
    parts = []
    labels = {"forward": "fwd", "lateral": "lat", "yaw_rate": "yaw"}
    for key in ("forward", "lateral", "yaw_rate"):  # the skill's own rates, and any other that fails
        if key not in (main, "yaw_rate") and ok.get(key, True):
            continue
        text = f"{labels[key]} {p[key]:+.2f}"
        parts.append(text if ok.get(key, True) else f"**{text}**")
    if rate["drift_m"] is not None and "drift" in ok:
        text = f"drift {rate['drift_m']:.2f} m"
        parts.append(text if ok["drift"] else f"**{text}**")
    if not rate["row_passed"]:
        parts.append(f"**row {rate['matched']:.2f}**")
    return ", ".join(parts)


def markdown(rows, args):
    if not rows:
        return ""
    names = [r["name"] for r in rows[0]["rates"]]
    refs = rows[0]["rates"]
    lines = [f"Locomotion check of `{args.run_dir}` (csi-rollout {args.trajectories} x {args.steps}, rollout seed "
             f"{args.seed}, csi-match, csi-check); a failing value in bold.", "",
             "| checkpoint | accuracy | falls | skills passing | margin | " +
             " | ".join(f"{n} (ref {r['reference']['forward']:+.2f}, {r['reference']['lateral']:+.2f}, "
                        f"{r['reference']['yaw_rate']:+.2f})" for n, r in zip(names, refs)) + " |",
             "|" + "---|" * (5 + len(names))]
    for r in rows:
        margin = "-" if r["margin"] is None else f"{r['margin']:+.2f}"
        acc = f"{r['accuracy']:.2f}" if r["accuracy_passed"] else f"**{r['accuracy']:.2f}**"
        falls = f"{100 * r['fall_rate']:.1f} %" if r["falls_passed"] else f"**{100 * r['fall_rate']:.1f} %**"
        steps = "" if r["env_steps"] is None else f" ({r['env_steps'] / 1e6:.1f}M)"
        lines.append(f"| {r['iteration']}{steps}{' passes' if r['passed'] else ''} | {acc} | {falls} | "
                     f"{r['skills_passing']} of {r['skills']} | {margin} | " +
                     " | ".join(cell(rate) for rate in r["rates"]) + " |")
    return "\n".join(lines) + "\n"


def write_atomically(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("run_dir")
    parser.add_argument("--dataset", required=True)
    parser.add_argument("-o", "--output", required=True, help="directory for the per-checkpoint checks and the table")
    parser.add_argument("--from", dest="first", type=int, default=0, help="first iteration to check")
    parser.add_argument("--every", type=int, default=1, help="check iterations that are multiples of this")
    parser.add_argument("--trajectories", type=int, default=60)
    parser.add_argument("--steps", type=int, default=200)
    parser.add_argument("--seed", type=int, default=1, help="csi-rollout's seed (its default, the check's)")
    parser.add_argument("--bin", default=os.path.join(os.path.dirname(HERE), "build", "bin"))
    parser.add_argument("--keep_rollouts", action="store_true")
    args = parser.parse_args()
    for name, value, least in (("--every", args.every, 1), ("--trajectories", args.trajectories, 1),
                               ("--steps", args.steps, 2), ("--from", args.first, 0)):
        if value < least:
            return fail(2, f"{name} {value} is below {least}", "see check-checkpoints.py --help")
    if not os.path.isdir(args.run_dir):
        return fail(2, f"no run directory '{args.run_dir}'", "give the csi-train run directory (-o of csi-train)")
    if not os.path.isfile(args.dataset):
        return fail(2, f"no dataset '{args.dataset}'", "give the dataset the run trained on (csi-label's output)")
    for tool in ("csi-rollout", "csi-match", "csi-check"):
        if not os.access(os.path.join(args.bin, tool), os.X_OK):
            return fail(2, f"no {tool} in '{args.bin}'", "build the tools (make build) or pass --bin")
    todo = checkpoints(args.run_dir, args.first, args.every)
    if not todo:
        return fail(2, f"no checkpoint_N.pt in '{args.run_dir}' from iteration {args.first} every {args.every}",
                    "train first, or lower --from / --every")
    rows = []
    for iteration in todo:
        out = os.path.join(args.output, str(iteration))
        summary_path = os.path.join(out, "summary.json")
        if not os.path.isfile(summary_path):
            try:
                check_one(args, iteration, out)
            except RuntimeError as e:
                return fail(3, f"checkpoint {iteration}: {e}", "the message above is the tool's own")
        with open(summary_path) as f:
            summary = json.load(f)
        sidecar = os.path.join(args.run_dir, f"checkpoint_{iteration}.pt.json")
        meta = {}
        if os.path.isfile(sidecar):
            with open(sidecar) as f:
                meta = json.load(f)
        rows.append(row_of(iteration, summary, meta))
        print(f"checkpoint {iteration}: {'passes' if summary['passed'] else 'fails'}, "
              f"{rows[-1]['skills_passing']} of {rows[-1]['skills']} skills"
              + ("" if rows[-1]["margin"] is None else f", margin {rows[-1]['margin']:+.2f}")
              + (f" (failing: {', '.join(rows[-1]['failing'])})" if rows[-1]["failing"] else ""))
    write_atomically(os.path.join(args.output, "checks.json"), json.dumps(rows, indent=2) + "\n")
    write_atomically(os.path.join(args.output, "checks.md"), markdown(rows, args))
    return 0


if __name__ == "__main__":
    sys.exit(main())
