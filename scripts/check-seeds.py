#!/usr/bin/env python3
"""A locomotion check's verdict over several seeds, from each seed's summary.json.

  check-seeds.py SEED=SUMMARY [SEED=SUMMARY ...] -o seeds.json [--required K] [--enforce]

Each SUMMARY is the summary.json that scripts/check-locomotion.py wrote for one seed's run of the
check (a missing one counts as a seed that failed: its run did not finish). The recipe passes
when at least K seeds pass (default: two thirds of them, rounded up: 2 of 3, the issue "CSI itself
carries the locomotion"). Writes seeds.json: one entry per seed (seed, passed, criteria with the
gait's among them, each skill's margin and gait), k of n, and per skill the smallest margin over
the seeds. Prints a line per seed; with --enforce exits 1 when the recipe fails, 2 on bad input.
"""
import argparse
import json
import math
import os
import sys


def seed_entry(seed, path):
    if not os.path.exists(path):
        return {"seed": seed, "passed": False, "summary": path, "error": "no summary: the run did not finish"}
    with open(path) as f:
        s = json.load(f)
    return {"seed": seed, "passed": bool(s["passed"]), "summary": os.path.abspath(path), "criteria": s["criteria"],
            "skills": [{"name": k["name"], "matched": k["matched"], "margin": k.get("margin"),
                        "passed": bool(k["row_passed"] and k["motion_passed"]), "gait": k.get("gait")}
                       for k in s["skills"]]}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("runs", nargs="+", metavar="SEED=SUMMARY")
    parser.add_argument("-o", "--output", required=True)
    parser.add_argument("--required", type=int, help="seeds that must pass (default: ceil(2n/3))")
    parser.add_argument("--enforce", action="store_true")
    args = parser.parse_args()
    try:
        pairs = [r.split("=", 1) for r in args.runs]
        if any(len(p) != 2 for p in pairs):
            raise ValueError(f"'{next(r for r in args.runs if '=' not in r)}' is not SEED=SUMMARY")
        seeds = [seed_entry(int(seed), path) for seed, path in pairs]
    except (OSError, ValueError, KeyError, TypeError) as e:
        print(f"check-seeds: error: {e}", file=sys.stderr)
        print("hint: give SEED=path/to/summary.json for every seed of the check", file=sys.stderr)
        return 2
    n = len(seeds)
    required = args.required if args.required is not None else math.ceil(2 * n / 3)
    k = sum(s["passed"] for s in seeds)
    names = next((s["skills"] for s in seeds if "skills" in s), [])
    per_skill = []
    for i, skill in enumerate(names):
        margins = [s["skills"][i]["margin"] for s in seeds if "skills" in s and s["skills"][i]["margin"] is not None]
        per_skill.append({"name": skill["name"], "passed_seeds": sum(s["skills"][i]["passed"] for s in seeds if "skills" in s),
                          "smallest_margin": min(margins) if margins else None})
    result = {"seeds": seeds, "passed_count": k, "of": n, "required": required, "passed": k >= required,
              "skills": per_skill}
    tmp = args.output + ".tmp"
    with open(tmp, "w") as f:
        json.dump(result, f, indent=2)
        f.write("\n")
    os.replace(tmp, args.output)
    for s in seeds:
        failed = [c for c, v in s.get("criteria", {}).items() if not v["passed"]]
        why = s.get("error") or ("" if s["passed"] else "failed: " + ", ".join(failed))
        print(f"  seed {s['seed']}: {'passed' if s['passed'] else 'FAILED'} {why}".rstrip())
    print(f"recipe {'passed' if result['passed'] else 'FAILED'}: {k} of {n} seeds (needs {required})")
    return 1 if args.enforce and not result["passed"] else 0


if __name__ == "__main__":
    sys.exit(main())
