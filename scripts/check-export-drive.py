#!/usr/bin/env python3
"""Does an exported policy drive the robot as its checkpoint does?

  check-export-drive.py --bin build/bin --checkpoint C.pt --onnx policy.onnx --robot R.yaml
                        --dataset D.npz -o drive.json [--steps 200] [--tolerance 1e-3] [--agree_steps 25] [--enforce]

For every skill of the deploy config beside the ONNX: examples/onnx-drive (OpenCV DNN and the
deploy config alone) and csi-rollout --default_start (the checkpoint in csi) each run the robot
from the default pose for --steps steps; the root position and joint angles are compared step by
step. A fall ends csi-rollout's trajectory (it resets the robot), so the comparison stops there
and reports how many steps it covered. Writes per skill the steps compared, the max and 95th
percentile of |difference| over them, and the first step where it reaches the tolerance. A
skill passes when its first --agree_steps steps (default 25, half a second at 50 Hz) agree
within the tolerance. Why not the whole trajectory: the two runtimes differ by ~1e-6 in float
rounding, and a robot's closed loop amplifies that as any chaotic system does once a joint
meets its limit or a foot its contact (a pinned H1 waving: 4e-6 at step 19, 8e-5 at 22, 0.1 rad
by 40; BRUCE walking: a 1e-3 gap at step 150 that closed again); a wrong observation layout,
normaliser or gain is off from the first steps. With --enforce exits 1 unless
every skill passed (0 otherwise), 2 on bad input.
"""
import argparse
import json
import os
import subprocess
import sys
import tempfile
import zipfile

import numpy as np
import yaml


def run(cmd):
    result = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    if result.returncode != 0:
        sys.exit(f"check-export-drive: error: {' '.join(cmd[:1])} exited {result.returncode}: {result.stderr.strip()}")


def compare(drive_csv, rollout_npz):
    drive = np.loadtxt(drive_csv, delimiter=",", ndmin=2)
    z = np.load(rollout_npz)
    layout = {f["name"]: f for f in json.loads(zipfile.ZipFile(rollout_npz).read("meta.json"))["state_layout"]}
    terminated = z["terminated"][0]
    n = int(np.argmax(terminated)) + 1 if terminated.any() else len(terminated)
    q_at = layout["q"]["offset"]
    q = z["states"][0][:n, q_at:q_at + layout["q"]["size"]]
    root = np.abs(drive[:n, 1:4] - z["root_pos"][0][:n]).max(axis=1)
    joints = np.abs(drive[:n, 4:] - q).max(axis=1)
    per_step = np.maximum(root, joints)
    return {"per_step": per_step,"steps_compared": n, "fell": bool(terminated.any()), "max_root_difference_m": float(root.max()),
            "max_joint_difference_rad": float(joints.max()), "max_difference": float(per_step.max()),
            "p95_difference": float(np.percentile(per_step, 95)),
            "joint_range_rad": float(np.abs(q - q[0]).max())}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("--bin", "--checkpoint", "--onnx", "--robot", "--dataset", "-o"):
        p.add_argument(name, required=True)
    p.add_argument("--steps", type=int, default=200)
    p.add_argument("--tolerance", type=float, default=1e-3)
    p.add_argument("--agree_steps", type=int, default=25)
    p.add_argument("--enforce", action="store_true")
    args = p.parse_args()
    if args.steps < 1 or args.agree_steps < 1 or not args.tolerance > 0:
        p.error(f"--steps {args.steps} and --agree_steps {args.agree_steps} must be >= 1, --tolerance {args.tolerance} > 0")
    config_path = os.path.splitext(args.onnx)[0] + ".yaml"
    try:
        with open(config_path) as f:
            skills = [s["name"] for s in yaml.safe_load(f)["skills"]]
    except (OSError, KeyError, TypeError, yaml.YAMLError) as e:
        print(f"check-export-drive: error: cannot read the deploy config '{config_path}': {e}", file=sys.stderr)
        return 2
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for k, name in enumerate(skills):
            csv, npz = os.path.join(tmp, f"drive{k}.csv"), os.path.join(tmp, f"rollout{k}.npz")
            run([os.path.join(args.bin, "onnx-drive"), args.onnx, config_path, args.robot, "--skill", str(k),
                 "--steps", str(args.steps), "-o", csv])
            run([os.path.join(args.bin, "csi-rollout"), "--checkpoint", args.checkpoint, "--dataset", args.dataset,
                 "--robot", args.robot, "-o", npz, "--num_trajectories", "1", "--steps", str(args.steps),
                 "--schedule", "list", "--labels", str(k), "--default_start", "--log_level", "warning"])
            row = {"skill": name, **compare(csv, npz)}
            per_step = row.pop("per_step")
            over = np.nonzero(per_step >= args.tolerance)[0]
            row["first_step_over_tolerance"] = int(over[0]) if len(over) else None
            row["agree_steps"] = args.agree_steps
            row["max_difference_agree_steps"] = float(per_step[:args.agree_steps].max())
            row["passed"] = (row["steps_compared"] >= min(args.agree_steps, args.steps)
                             and row["max_difference_agree_steps"] < args.tolerance)
            rows.append(row)
            print(f"{name}: {row['steps_compared']} steps compared{' (fell)' if row['fell'] else ''}, "
                  f"first {args.agree_steps}: max |difference| {row['max_difference_agree_steps']:.2e}; all: 95th percentile "
                  f"{row['p95_difference']:.2e}, max {row['max_difference']:.2e}, from step {row['first_step_over_tolerance']} (joints range {row['joint_range_rad']:.3f} rad)"
                  f" {'ok' if row['passed'] else 'FAIL'}")
    summary = {"steps": args.steps, "tolerance": args.tolerance, "skills": rows, "passed": all(r["passed"] for r in rows)}
    with open(args.o + ".tmp", "w") as f:
        json.dump(summary, f, indent=1)
    os.replace(args.o + ".tmp", args.o)
    return 1 if args.enforce and not summary["passed"] else 0


if __name__ == "__main__":
    sys.exit(main())
