#!/usr/bin/env python3
"""The sim-to-sim report: one policy judged by the same check in two simulators, side by side.

  sim2sim-table.py NAME=SUMMARY.json NAME=SUMMARY.json ... -o REPORT.md [--title TITLE] [--video NAME=FILE ...]

Each SUMMARY.json is csi-check's summary of the policy's rollouts in one simulator (csi-sim2sim
--simulator ...). The report holds the check's criteria (accuracy, every row, falls, motion,
gait) and, per skill, the matched share, the forward and yaw rates against the references', the
joint swing against the clips' and the cadence, one column per simulator; then the videos.
Exit 0 on success, 2 on bad arguments, 4 on a summary that is not csi-check's.
"""
import json
import os
import sys


def fail(code, message):
    print("sim2sim-table.py: error: " + message, file=sys.stderr)
    sys.exit(code)


def parse(argv):
    summaries, videos, output, title = [], [], None, "Sim-to-sim: the check in each simulator"
    i = 0
    while i < len(argv):
        arg = argv[i]
        if arg in ("-o", "--title", "--video"):
            if i + 1 >= len(argv):
                fail(2, arg + " needs a value")
            value = argv[i + 1]
            i += 2
            if arg == "-o":
                output = value
            elif arg == "--title":
                title = value
            else:
                if "=" not in value:
                    fail(2, "--video '" + value + "' is not NAME=FILE")
                videos.append(tuple(value.split("=", 1)))
            continue
        if "=" not in arg:
            fail(2, "'" + arg + "' is not NAME=SUMMARY.json")
        summaries.append(tuple(arg.split("=", 1)))
        i += 1
    if len(summaries) < 1 or output is None:
        fail(2, "usage: sim2sim-table.py NAME=SUMMARY.json ... -o REPORT.md [--title T] [--video NAME=FILE ...]")
    return summaries, videos, output, title


def load(name, path):
    try:
        with open(path) as f:
            summary = json.load(f)
    except OSError as e:
        fail(3, "cannot read '%s': %s" % (path, e.strerror))
    except ValueError as e:
        fail(4, "'%s' is not JSON: %s" % (path, e))
    if not isinstance(summary, dict) or "criteria" not in summary or "skills" not in summary:
        fail(4, "'%s' is not a csi-check summary (no criteria and skills)" % path)
    return name, summary


def verdict(ok):
    return "pass" if ok else "FAIL"


def main(argv):
    summaries, videos, output, title = parse(argv)
    loaded = [load(n, p) for n, p in summaries]
    names = [n for n, _ in loaded]
    lines = ["# " + title, "", "| criterion | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
    criteria = [("accuracy", "accuracy (>= %s)"), ("every_row", "every row (>= %s)"), ("fall_rate", "falls (< %s)")]
    for key, label in criteria:
        cells = []
        for _, s in loaded:
            c = s["criteria"].get(key, {})
            # Falls: of the rollout csi-check --falls counted (or of the matched one, unnamed).
            over = " of %d" % c["trajectories"] if key == "fall_rate" and c.get("trajectories") else ""
            cells.append("%.3f%s %s" % (c.get("value", float("nan")), over, verdict(c.get("passed", False))))
        threshold = loaded[0][1]["criteria"].get(key, {}).get("threshold", "?")
        lines.append("| " + label % threshold + " | " + " | ".join(cells) + " |")
    def margin(m):  # null when no skill could be measured (too few steps)
        return ("%+.2f" % m["margin"] if m.get("margin") is not None else "-") + " " + verdict(m.get("passed", False))
    lines.append("| motion (least margin) | " + " | ".join(margin(s["criteria"]["motion"]) for _, s in loaded) + " |")
    lines.append("| gait | " + " | ".join(verdict(s["criteria"].get("gait", {}).get("passed", False)) for _, s in loaded) + " |")
    lines.append("| **the check** | " + " | ".join("**%s**" % verdict(s.get("passed", False)) for _, s in loaded) + " |")
    lines += ["", "Per skill: matched share; forward m/s and yaw rad/s (the references'); joint swing as a share of the",
              "clips' and cadence /s (the clips'); the skill's verdict.", ""]
    lines += ["| skill | " + " | ".join(names) + " |", "|---|" + "---|" * len(names)]
    skill_names = [k["name"] for k in loaded[0][1]["skills"]]
    for index, skill in enumerate(skill_names):
        cells = []
        for _, s in loaded:
            if index >= len(s["skills"]) or s["skills"][index]["name"] != skill:
                fail(4, "the summaries do not list the same skills in one order (%s)" % skill)
            k = s["skills"][index]
            policy, reference, gait = k["policy"], k["reference"], k.get("gait") or {}
            swing = (gait.get("amplitude") or {}).get("ratio")
            cadence = gait.get("cycles_per_s") or {}
            def rate(v):
                return "%+.2f" % v if v is not None else "-"
            cells.append("%.2f; %s (%s), %s (%s); x%s at %s (%s) /s; %s" % (
                k["matched"], rate(policy.get("forward")), rate(reference.get("forward")), rate(policy.get("yaw_rate")),
                rate(reference.get("yaw_rate")),
                "%.2f" % swing if swing is not None else "-",
                "%.1f" % cadence["policy"] if cadence.get("policy") is not None else "-",
                "%.1f" % cadence["reference"] if cadence.get("reference") is not None else "-",
                verdict(k.get("row_passed", False) and k.get("motion_passed", False))))
        lines.append("| " + skill + " | " + " | ".join(cells) + " |")
    if videos:
        lines += ["", "Videos: " + ", ".join("%s `%s`" % (n, os.path.relpath(f, os.path.dirname(os.path.abspath(output))))
                                             for n, f in videos) + "."]
    text = "\n".join(lines) + "\n"
    tmp = output + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, output)
    print(output)


if __name__ == "__main__":
    main(sys.argv[1:])
