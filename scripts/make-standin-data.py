#!/usr/bin/env python3
"""Stand-in mocap for `make experiments SCALE=smoke` where `make data` cannot download.

Writes DATA_DIR in the layout of scripts/fetch-data.sh, every file the experiment manifests
(data/skills/{h_*,q_locomotion,scalability_h1}.yaml) name, from the real clips in
../shared/data: each CMU trial SS_TT.amc is CMU 02_01 (a walk) looped to LENGTH seconds with
02.asf as SS.asf, each dog key-point file is dog_walk00 looped to as many frames. The motions
do not match their labels: this checks the plumbing (every method on
every task, a report per task), not learning.

  scripts/make-standin-data.py SHARED_DATA DATA_DIR [--seconds 8]
"""
import argparse
import os
import re
import sys

MANIFESTS = ["h_locomotion", "h_walkstyle", "q_locomotion", "h_interaction", "scalability_h1"]


def needed_sources(root):
    sources = set()
    for name in MANIFESTS:
        with open(os.path.join(root, "data", "skills", name + ".yaml")) as f:
            for match in re.finditer(r"source: '\{data_dir\}/([^']+)'", f.read()):
                sources.add(match.group(1))
    return sorted(sources)


def amc_frames(path):
    """The frames of an AMC file as lists of lines, and its header lines."""
    header, frames = [], []
    with open(path) as f:
        for line in f:
            if line.strip().isdigit():
                frames.append([])
            elif frames:
                frames[-1].append(line)
            else:
                header.append(line)
    return header, frames


def write_looped_amc(source, target, frames_wanted):
    header, frames = amc_frames(source)
    with open(target + ".part", "w") as out:
        out.writelines(header)
        for i in range(frames_wanted):
            out.write("%d\n" % (i + 1))
            out.writelines(frames[i % len(frames)])
    os.replace(target + ".part", target)


def write_looped_lines(source, target, lines_wanted):
    with open(source) as f:
        lines = [l for l in f if l.strip()]
    with open(target + ".part", "w") as out:
        for i in range(lines_wanted):
            out.write(lines[i % len(lines)])
    os.replace(target + ".part", target)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("shared_data")
    parser.add_argument("data_dir")
    parser.add_argument("--seconds", type=float, default=8.0, help="length of every stand-in clip")
    args = parser.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    asf = os.path.join(args.shared_data, "mocap", "cmu", "asf_amc", "02.asf")
    amc = os.path.join(args.shared_data, "mocap", "cmu", "asf_amc", "02_01.amc")
    dog = os.path.join(args.shared_data, "mocap", "dog", "motion_imitation_dog_joint_pos", "dog_walk00_joint_pos.txt")
    for path in (asf, amc, dog):
        if not os.path.isfile(path):
            print("make-standin-data: error: '%s' is missing (the shared data)" % path, file=sys.stderr)
            return 3
    for relative in needed_sources(root):
        target = os.path.join(args.data_dir, relative)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        if relative.endswith(".amc"):
            write_looped_amc(amc, target, int(args.seconds * 120))  # CMU AMC: 120 fps
            subject = os.path.basename(relative).split("_")[0]
            with open(asf) as f, open(os.path.join(os.path.dirname(target), subject + ".asf"), "w") as out:
                out.write(f.read())
        else:
            write_looped_lines(dog, target, int(args.seconds * 60) + 2500)  # dog crops reach frame 2450
        print(target)
    return 0


if __name__ == "__main__":
    sys.exit(main())
