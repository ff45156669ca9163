#!/usr/bin/env python3
"""Does an exported policy drive the robot as its checkpoint does?

  check-export-drive.py --bin build/bin --checkpoint C.pt --onnx policy.onnx --robot R.yaml
                        --dataset D.npz -o drive.json [--steps 200] [--tolerance 1e-3] [--enforce]

For every skill of the deploy config beside the ONNX: examples/onnx-drive (OpenCV DNN and the
deploy config alone) and csi-rollout --default_start (the checkpoint in csi) each run the robot
from the default pose for --steps steps; the root position and joint angles are compared step by
step. A fall ends csi-rollout's trajectory (it resets the robot), so the comparison stops there
and reports how many steps it covered. Writes the per-skill steps compared, the max and the 95th
percentile over the steps of |difference|; a skill passes when it was compared over all steps,
95 % of them within the tolerance and every one within 10 x the tolerance. Why not the max alone:
the two runtimes differ by ~1e-6 in float rounding, and a foot contact that this flips opens a
gap of ~1e-3 for a few steps that then closes (seen on BRUCE's Walk Forward at step 150 of 200);
a wrong observation layout or normaliser is off in every step. With --enforce exits 1 unless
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
    return {"steps_compared": n, "fell": bool(terminated.any()), "max_root_difference_m": float(root.max()),
            "max_joint_difference_rad": float(joints.max()), "max_difference": float(per_step.max()),
            "p95_difference": float(np.percentile(per_step, 95)),
            "joint_range_rad": float(np.abs(q - q[0]).max())}


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    for name in ("--bin", "--checkpoint", "--onnx", "--robot", "--dataset", "-o"):
        p.add_argument(name, required=True)
    p.add_argument("--steps", type=int, default=200)
    p.add_argument("--tolerance", type=float, default=1e-3)
    p.add_argument("--enforce", action="store_true")
    args = p.parse_args()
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
            row["passed"] = (row["steps_compared"] == args.steps and row["p95_difference"] < args.tolerance
                             and row["max_difference"] < 10 * args.tolerance)
            rows.append(row)
            print(f"{name}: {row['steps_compared']} steps compared{' (fell)' if row['fell'] else ''}, "
                  f"|difference| 95th percentile {row['p95_difference']:.2e}, max {row['max_difference']:.2e} (joints range {row['joint_range_rad']:.3f} rad)"
                  f" {'ok' if row['passed'] else 'FAIL'}")
    summary = {"steps": args.steps, "tolerance": args.tolerance, "skills": rows, "passed": all(r["passed"] for r in rows)}
    with open(args.o + ".tmp", "w") as f:
        json.dump(summary, f, indent=1)
    os.replace(args.o + ".tmp", args.o)
    return 1 if args.enforce and not summary["passed"] else 0


if __name__ == "__main__":
    sys.exit(main())
