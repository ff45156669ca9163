#!/usr/bin/env python3
"""A shipped model's MODEL_CARD.md, written from what the model directory and its run hold.

Nothing in a card is typed by hand: the skills, files and sizes come from models/NAME/ (the slim
checkpoint's header, policy.yaml, summary.json), the recipe (config, seed, iterations, env steps,
wall clock, commit) from the run directory csi-train wrote, the dataset's clips and sources from
its manifest. pipelines/models.mk runs it; exit 4 when an input is missing or not what it should be.
"""
import argparse
import csv
import json
import os
import sys

import yaml


def fail(message, hint):
    print(f"model-card: error: {message}", file=sys.stderr)
    print(f"hint: {hint}", file=sys.stderr)
    sys.exit(4)


def load_json(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError) as e:
        fail(f"cannot read '{path}': {e}", "run the model's make target (pipelines/models.mk)")


def training_seconds(log_path):
    """Training wall clock from csi-train's log.csv: each iteration's measured stages."""
    stages = ["seconds_env", "seconds_inference", "seconds_ppo", "seconds_discriminator", "seconds_allreduce"]
    total = 0.0
    with open(log_path) as f:
        for row in csv.DictReader(f):
            total += sum(float(row[s]) for s in stages if row.get(s))
    return total


def size_text(n):
    return f"{n / 1e6:.2f} MB" if n >= 1e5 else f"{n / 1e3:.1f} kB"


def criteria_rows(summary):
    rows = []
    for name, c in summary.get("criteria", {}).items():
        value = c.get("value", c.get("margin", ""))
        bound = c.get("threshold", "")
        if name == "gait":
            value, bound = "", f"amplitude ratio >= {c.get('amplitude')}, cadence within x{c.get('cadence')}"
        value = f"{value:.3f}" if isinstance(value, float) else value
        rows.append(f"| {name} | {value} | {bound} | {'pass' if c.get('passed') else 'FAIL'} |")
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--model", required=True, help="models/NAME: model.pt(.json), policy.onnx, policy.yaml, summary.json, sheet.png")
    parser.add_argument("--run", required=True, help="csi-train's run directory (config.json, log.csv)")
    parser.add_argument("--manifest", required=True, help="the dataset's manifest (data/skills/*.yaml)")
    parser.add_argument("--config", default="", help="the csi-train --config file of the run")
    parser.add_argument("--title", required=True)
    parser.add_argument("--make", required=True, help="the command that retrains the model")
    parser.add_argument("--limits", default="", help="known limits beyond the check's failed criteria")
    parser.add_argument("-o", "--output", required=True)
    args = parser.parse_args()

    header = load_json(os.path.join(args.model, "model.pt.json"))
    summary = load_json(os.path.join(args.model, "summary.json"))
    config = load_json(os.path.join(args.run, "config.json"))
    log = os.path.join(args.run, "log.csv")
    if not os.path.isfile(log):
        fail(f"'{log}' is missing", "pass the run directory csi-train wrote (--run)")
    try:
        with open(os.path.join(args.model, "policy.yaml")) as f:
            deploy = yaml.safe_load(f)
        with open(args.manifest) as f:
            manifest = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        fail(f"cannot read the deploy config or the manifest: {e}", "run the model's make target")
    if not isinstance(deploy, dict) or not isinstance(manifest, dict):
        fail("the deploy config or the manifest is not a map", "pass csi-export's policy.yaml and a data/skills manifest")

    options = config.get("options", config)
    producer = header.get("producer", {})
    files = sorted(f for f in os.listdir(args.model) if f != "MODEL_CARD.md")
    sizes = {f: os.path.getsize(os.path.join(args.model, f)) for f in files}
    hours = training_seconds(log) / 3600
    with open(log) as f:
        rows = list(csv.DictReader(f))
    trained = rows[-1]["iteration"] if rows else "?"
    lines = [
        f"# {args.title}",
        "",
        "Written by scripts/model-card.py from this directory and the run that trained it "
        "(pipelines/models.mk); do not edit by hand.",
        "",
        f"Robot `{header.get('robot')}`, method `{header.get('method', 'csi')}`, "
        f"{len(deploy.get('skills', []))} skills (the `skill` input's one-hot rows):",
        "",
        "| index | skill | captions |",
        "|---|---|---|",
    ]
    for s in deploy.get("skills", []):
        lines.append(f"| {s.get('index')} | {s.get('name')} | {'; '.join(s.get('captions') or [])} |")
    lines += ["", "## Files", "", "| file | size |", "|---|---|"]
    lines += [f"| `{f}` | {size_text(sizes[f])} |" for f in files]
    lines += [f"| total | {size_text(sum(sizes.values()))} |", "",
              "`model.pt` is the slim checkpoint (policy, value, discriminator and normalisers; no optimiser "
              "states) that csi-rollout, csi-command and csi-export read; `policy.onnx` and `policy.yaml` are "
              "csi-export's graph and deploy config; `sheet.png` a contact sheet of its rollouts, a row per skill.",
              "", "## Recipe", "",
              f"- retrain: `{args.make}`",
              f"- config: `{args.config or '(options only)'}`, seed {options.get('seed')}, "
              f"threads {options.get('threads')}",
              f"- {trained} iterations trained, the kept checkpoint iteration {header.get('iteration')} "
              f"({header.get('env_steps'):,} env steps; the one csi-train's evaluation measured best when it is not the last)",
              f"- training wall clock {hours:.2f} h (log.csv's stage timings, on the machine the run had)",
              f"- trained by csi {producer.get('version', '?')} at commit `{producer.get('git_commit', '?')}`; "
              f"checkpoint format version {header.get('format_version')}",
              "", "## Dataset", "",
              f"Manifest `{args.manifest}`:", "", "| clip | skill | source |", "|---|---|---|"]
    for clip in manifest.get("clips", []):
        if isinstance(clip, dict):
            source = clip.get("source", "")
            lines.append(f"| {clip.get('name', '')} | {clip.get('label', '')} | `{source}` |")
            if isinstance(clip.get("mirror"), dict):
                lines.append(f"| {clip.get('name', '')} (mirrored) | {clip['mirror'].get('label', '')} | `{source}` |")
    lines += ["", "## Check", "",
              f"csi-check on the run's rollouts: **{'passed' if summary.get('passed') else 'FAILED'}**.", "",
              "| criterion | value | bound | verdict |", "|---|---|---|---|"] + criteria_rows(summary)
    limits = [f"- fails `{n}`" for n, c in summary.get("criteria", {}).items() if not c.get("passed")]
    if args.limits:
        limits.append(f"- {args.limits}")
    lines += ["", "## Known limits", ""] + (limits or ["- none measured beyond the check's criteria"]) + [""]
    tmp = args.output + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines))
    os.replace(tmp, args.output)
    print(args.output)
    return 0


if __name__ == "__main__":
    sys.exit(main())
