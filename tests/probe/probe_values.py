#!/usr/bin/env python3
"""Value-level hostile-input probe: every input kind, mutated where its numbers and counts are,
run through every tool that reads it, one process at a time under a time and memory limit.

  probe_values.py --bin build/bin --src . --work DIR [--shared ../shared/data] [--mutants 5000]
                  [--seed 1] [--timeout 30] [--memory_mb 4096] [--kinds bvh,urdf,...] [-o probe.json]

A run is a finding when it dies by a signal (crash), runs past --timeout (hang), runs out of
memory under the limit (exit 1 "out of memory"), exits 1 (a failure no documented code names),
exits with a code csi does not document, fails without a `TOOL: error: <text>` line, or fails
and leaves its output (or a .tmp beside it). Exit 0 is fine: a mutant within the bounds is a
valid input. Prints a table of runs, refusals and findings per kind and writes them (with every
finding's command and stderr) to -o. Exit 0 when there is no finding, 1 otherwise, 2 on bad
arguments.
"""
import argparse
import io
import json
import os
import random
import re
import resource
import shutil
import struct
import subprocess
import sys
import time
import zipfile

VALUES = ["nan", "-nan", "inf", "-inf", ".nan", ".inf", "0", "-0", "-1", "-3", "1e308", "-1e308", "1e-308", "1e300",
          "1e20", "1e9", "4294967296", "2147483648", "9223372036854775807", "0.0001", "abc", ""]
JSON_VALUES = [float("nan"), float("inf"), -1, 0, 1e308, -1e308, 1e-308, 1e9, 2 ** 32, 2 ** 63, "abc", "", None, [], {}, [1, 2],
               True]
NUMBER = re.compile(rb"(?<![A-Za-z_])-?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?")
DOCUMENTED = {0, 1, 2, 3, 4, 5, 130}


# ---- mutations ----------------------------------------------------------------------------------
def mutate_text(data, rng):
    """Numbers replaced by extremes, lines repeated, dropped or cut: values, not bytes."""
    numbers = list(NUMBER.finditer(data))
    lines = data.split(b"\n")
    kind = rng.random()
    if numbers and kind < 0.55:
        picks = rng.sample(numbers, min(len(numbers), rng.choice([1, 1, 1, 3, 10])))
        out, last = [], 0
        for m in sorted(picks, key=lambda m: m.start()):
            out += [data[last:m.start()], rng.choice(VALUES).encode()]
            last = m.end()
        return b"".join(out) + data[last:]
    if kind < 0.7 and len(lines) > 1:
        i = rng.randrange(len(lines))
        return b"\n".join(lines[:i + 1] + [lines[i]] * rng.choice([1, 1, 1000]) + lines[i + 1:])
    if kind < 0.8 and len(lines) > 1:
        i = rng.randrange(len(lines))
        return b"\n".join(lines[:i] + lines[i + 1:])
    if kind < 0.9:
        return data[:rng.randrange(len(data) + 1)]
    if numbers:  # a number made huge in count: a row of values, or a count far past the data
        m = rng.choice(numbers)
        return data[:m.start()] + rng.choice([b"1000000000", b"99999999999", b", ".join([m.group()] * 1000)]) + data[m.end():]
    return data + b"\n" + rng.choice(VALUES).encode()


def mutate_json_value(value, rng):
    """One leaf of a JSON document (meta.json, a sidecar, metrics) replaced, or one key dropped."""
    paths = []

    def walk(node, path):
        if isinstance(node, dict):
            for k, v in node.items():
                walk(v, path + [k])
        elif isinstance(node, list) and node:
            for i, v in enumerate(node[:50]):
                walk(v, path + [i])
        paths.append(path)

    walk(value, [])
    path = rng.choice([p for p in paths if p] or [[]])
    if not path:
        return rng.choice(JSON_VALUES)
    parent = value
    for key in path[:-1]:
        parent = parent[key]
    if isinstance(parent, dict) and rng.random() < 0.15:
        del parent[path[-1]]
    else:
        current = parent[path[-1]]
        if isinstance(current, (int, float)) and not isinstance(current, bool) and rng.random() < 0.7:
            parent[path[-1]] = rng.choice(JSON_VALUES[:10])
        else:
            parent[path[-1]] = rng.choice(JSON_VALUES)
    return value


def dump_json(value):
    return json.dumps(value, allow_nan=True).replace("Infinity", "1e999").encode()


def mutate_json(data, rng):
    try:
        value = json.loads(data)
    except ValueError:
        return mutate_text(data, rng)
    return dump_json(mutate_json_value(value, rng))


def mutate_binary(data, rng):
    """A 4- or 8-byte word of the file overwritten with an extreme integer or float."""
    data = bytearray(data)
    for _ in range(rng.choice([1, 1, 4])):
        width = rng.choice([4, 8])
        at = rng.randrange(max(1, len(data) - width)) & ~(width - 1)
        word = rng.choice([b"\xff" * width, b"\x00" * width, b"\x7f" + b"\xff" * (width - 1),
                           struct.pack("<f", float("nan")) if width == 4 else struct.pack("<d", float("nan")),
                           struct.pack("<f", float("inf")) if width == 4 else struct.pack("<d", 1e308)])
        data[at:at + width] = word
    return bytes(data)


def mutate_npz(data, rng):
    """meta.json's values, or one array's values (nan, inf, extremes), of a csi artifact."""
    import numpy as np  # only the artifact kinds need numpy

    with zipfile.ZipFile(io.BytesIO(data)) as archive:
        members = {name: archive.read(name) for name in archive.namelist()}
    if rng.random() < 0.6:
        members["meta.json"] = dump_json(mutate_json_value(json.loads(members["meta.json"]), rng))
    else:
        name = rng.choice([n for n in members if n.endswith(".npy")])
        array = np.load(io.BytesIO(members[name]))
        if array.size:
            flat = array.reshape(-1).copy()
            for _ in range(rng.choice([1, 1, 10])):
                i = rng.randrange(flat.size)
                if flat.dtype.kind == "f":
                    flat[i] = rng.choice([np.nan, np.inf, -np.inf, 1e308, -1e308, 1e-308])
                elif flat.dtype.kind in "iu":
                    flat[i] = rng.choice([np.iinfo(flat.dtype).max, np.iinfo(flat.dtype).min, -1 if flat.dtype.kind == "i" else 0])
            buffer = io.BytesIO()
            np.save(buffer, flat.reshape(array.shape))
            members[name] = buffer.getvalue()
    out = io.BytesIO()
    with zipfile.ZipFile(out, "w") as archive:
        for name, content in members.items():
            archive.writestr(name, content)
    return out.getvalue()


# ---- the kinds ----------------------------------------------------------------------------------
class Kind:
    """An input kind: its base file, how it is mutated, and the commands that read it. A command is
    a list with {input} (the mutant) and {out} (the output it must not leave on failure)."""

    def __init__(self, name, base, mutate, commands, suffix=None, setup=None):
        self.name, self.base, self.mutate, self.commands = name, base, mutate, commands
        self.suffix = suffix or os.path.splitext(base)[1]
        self.setup = setup  # mutant path -> None: puts files the mutant needs beside it


def prepare(args, work):
    """The valid inputs the mutants start from, made by the tools themselves where they are artifacts."""
    b, s = args.bin, args.src
    base = os.path.join(work, "base")
    shutil.rmtree(base, ignore_errors=True)
    os.makedirs(base)

    def tool(*cmd):
        subprocess.run([os.path.join(b, cmd[0])] + list(cmd[1:]) + ["--log_level", "quiet"], check=True, stdout=subprocess.DEVNULL)

    bruce, h1 = f"{s}/data/robots/bruce/bruce.yaml", f"{s}/data/robots/h1/h1.yaml"
    walk = f"{s}/data/mocap/demo/walk.bvh"
    tool("csi-retarget", walk, "--robot", bruce, "-o", f"{base}/motion.npz", "--end", "1")
    manifest = open(f"{s}/data/skills/demo_bruce.yaml").read().replace("../", f"{s}/data/")
    open(f"{base}/manifest.yaml", "w").write(manifest)
    tool("csi-label", f"{base}/manifest.yaml", "-o", f"{base}/dataset.npz")
    tool("csi-train", "--dataset", f"{base}/dataset.npz", "-o", f"{base}/run", "--iterations", "2", "--num_envs", "4",
         "--horizon", "8", "--minibatch_size", "32", "--discriminator_batch", "32", "--checkpoint_every", "2", "--threads", "1")
    ckpt = f"{base}/run/checkpoint_2.pt"
    tool("csi-rollout", "--checkpoint", ckpt, "-o", f"{base}/rollouts.npz", "--num_trajectories", "8", "--steps", "20",
         "--threads", "1")
    tool("csi-match", "--trajectories", f"{base}/rollouts.npz", "--dataset", f"{base}/dataset.npz", "-o", f"{base}/coverage.json")
    tool("csi-export", "--checkpoint", ckpt, "-o", f"{base}/policy.onnx")
    # csi-train's options as a --config file reads them: domain randomisation's values (the run's
    # size stays on the command line, so that an accepted mutant trains one small iteration).
    open(f"{base}/train.yaml", "w").write("dr_friction: [0.5, 1.25]\ndr_gain_scale: [0.9, 1.1]\ndr_motor_strength: [0.9, 1.1]\n"
                                          "dr_max_delay_steps: 2\ndr_push_interval_s: 0.1\ndr_push_velocity: 0.5\n"
                                          "dr_observation_noise: [joint_velocities=1.5, projected_gravity=0.05]\n")
    open(f"{base}/render.yaml", "w").write("size: 64x48\nfps: 10\nstart: 0.1\nend: 0.5\nazimuth_deg: 30\nelevation_deg: 15\n"
                                           "distance: 2.5\nsheet_frames: 2\nsheet_columns: 2\n")
    open(f"{base}/script.tsv", "w").write("0\twalk forward\n0.2\tstand still\n")
    shutil.copytree(f"{s}/data/robots/bruce", f"{base}/bruce")
    q = lambda *cmd: list(cmd)  # noqa: E731 (a command template)
    kinds = [
        Kind("bvh", walk, mutate_text, [q("csi-inspect", "--validate", "{input}"),
                                        q("csi-retarget", "{input}", "--robot", bruce, "-o", "{out}.npz", "--end", "0.5")]),
        Kind("urdf", f"{base}/bruce/bruce.urdf", mutate_text, [q("csi-inspect", "--validate", "{dir}/bruce.yaml")],
             setup=lambda path: robot_beside(base, path)),
        Kind("robot_yaml", bruce, mutate_text, [q("csi-inspect", "--validate", "{input}"),
                                                q("csi-retarget", walk, "--robot", "{input}", "-o", "{out}.npz", "--end", "0.5")],
             setup=lambda path: robot_beside(base, path)),
        Kind("map", f"{s}/data/maps/cmu_cgspeed_bvh_bruce.yaml", mutate_text,
             [q("csi-retarget", walk, "--robot", bruce, "--map", "{input}", "-o", "{out}.npz", "--end", "0.5")]),
        Kind("manifest", f"{base}/manifest.yaml", mutate_text, [q("csi-label", "{input}", "-o", "{out}.npz")]),
        Kind("config_yaml", f"{base}/render.yaml", mutate_text,
             [q("csi-render", f"{base}/motion.npz", "--config", "{input}", "--sheet", "{out}.png")]),
        Kind("motion_npz", f"{base}/motion.npz", mutate_npz, [q("csi-inspect", "--validate", "{input}"),
                                                               q("csi-render", "{input}", "--sheet", "{out}.png", "--size", "64x48",
                                                                 "--end", "0.3", "--sheet_frames", "2")]),
        Kind("dataset_npz", f"{base}/dataset.npz", mutate_npz,
             [q("csi-inspect", "--validate", "{input}"),
              q("csi-match", "--trajectories", f"{base}/rollouts.npz", "--dataset", "{input}", "-o", "{out}.json")]),
        Kind("trajectories_npz", f"{base}/rollouts.npz", mutate_npz,
             [q("csi-match", "--trajectories", "{input}", "--dataset", f"{base}/dataset.npz", "-o", "{out}.json"),
              q("csi-apd", "--trajectories", "{input}", "-o", "{out}.json", "--samplings", "2", "--sample_size", "4")]),
        Kind("checkpoint_sidecar", ckpt + ".json", mutate_json,
             [q("csi-inspect", "--validate", "{stem}"), q("csi-export", "--checkpoint", "{stem}", "-o", "{out}.onnx")],
             suffix=".pt.json", setup=lambda path: shutil.copy(ckpt, path[:-len(".json")])),
        Kind("checkpoint_pt", ckpt, mutate_binary, [q("csi-inspect", "--validate", "{input}"),
                                                     q("csi-export", "--checkpoint", "{input}", "-o", "{out}.onnx")],
             setup=lambda path: shutil.copy(ckpt + ".json", path + ".json")),
        Kind("deploy_config", f"{base}/policy.yaml", mutate_text,
             [q("csi-sim2sim", "--policy", f"{base}/policy.onnx", "--deploy_config", "{input}", "--num_trajectories", "2", "--steps", "5",
                "--threads", "1", "-o", "{out}.npz")]),
        Kind("train_options", f"{base}/train.yaml", mutate_text,
             [q("csi-train", "--config", "{input}", "--dataset", f"{base}/dataset.npz", "-o", "{out}_run", "--iterations", "1",
                "--num_envs", "4", "--horizon", "8", "--minibatch_size", "32", "--discriminator_batch", "32", "--threads", "1")]),
        Kind("metrics_json", f"{base}/coverage.json", mutate_json, [q("csi-check", "{input}", "-o", "{out}.json")]),
        Kind("command_script", f"{base}/script.tsv", mutate_text,
             [q("csi-command", "--checkpoint", ckpt, "--script", "{input}", "-o", "{out}.npz", "--hold", "0.2", "--threads", "1")]),
    ]
    shared = args.shared
    if shared and os.path.isdir(shared):
        aliengo = f"{s}/data/robots/aliengo/aliengo.yaml"
        amc = open(f"{shared}/mocap/cmu/asf_amc/02_01.amc", "rb").read()
        cut = amc[:re.search(rb"\n31\n", amc).start() + 1] if re.search(rb"\n31\n", amc) else amc
        open(f"{base}/02_01.amc", "wb").write(cut)
        shutil.copy(f"{shared}/mocap/cmu/asf_amc/02.asf", f"{base}/02.asf")
        kinds += [
            Kind("fbx", f"{shared}/mocap/cmu/fbx/07_01_cmu.fbx", mutate_binary,
                 [q("csi-inspect", "{input}"), q("csi-retarget", "{input}", "--robot", bruce, "--map", f"{s}/data/maps/cmu_fbx_bruce.yaml",
                                                  "-o", "{out}.npz", "--end", "0.3")]),
            Kind("asf", f"{base}/02.asf", mutate_text,
                 [q("csi-retarget", f"{base}/02_01.amc", "--asf", "{input}", "--robot", h1, "--map", f"{s}/data/maps/cmu_asf_h1.yaml",
                    "-o", "{out}.npz")]),
            Kind("amc", f"{base}/02_01.amc", mutate_text,
                 [q("csi-retarget", "{input}", "--asf", f"{base}/02.asf", "--robot", h1, "--map", f"{s}/data/maps/cmu_asf_h1.yaml",
                    "-o", "{out}.npz")]),
            Kind("keypoints", f"{shared}/mocap/dog/motion_imitation_dog_joint_pos/dog_trot_joint_pos.txt", mutate_text,
                 [q("csi-inspect", "{input}"), q("csi-retarget", "{input}", "--robot", aliengo, "--map",
                                                  f"{s}/data/maps/motion_imitation_dog_aliengo.yaml", "-o", "{out}.npz", "--fps", "60",
                                                  "--end", "0.5")]),
            Kind("amp_json", f"{shared}/reference/amp_for_hardware_aliengo/mocap_motions_aliengo/trot0.txt", mutate_json,
                 [q("csi-inspect", "{input}")]),
        ]
    return kinds


def robot_beside(base, path):
    """A mutant URDF (or robot yaml) needs the rest of BRUCE's directory beside it."""
    directory = os.path.dirname(path)
    for name in os.listdir(f"{base}/bruce"):
        source, target = f"{base}/bruce/{name}", os.path.join(directory, name)
        if not os.path.exists(target):
            (shutil.copytree if os.path.isdir(source) else shutil.copy)(source, target)


# ---- running ------------------------------------------------------------------------------------
def limit(memory_mb):
    def apply():
        resource.setrlimit(resource.RLIMIT_DATA, (memory_mb << 20, memory_mb << 20))
        resource.setrlimit(resource.RLIMIT_CORE, (0, 0))
    return apply


def judge(tool, command, result, timed_out, outputs):
    if timed_out:
        return "hang"
    rc = result.returncode
    err = result.stderr.decode("utf-8", "replace")
    if rc < 0:
        return f"crash (signal {-rc})"
    if rc == 0:
        return None
    if "out of memory" in err:
        return "memory"
    if rc not in DOCUMENTED:
        return f"undocumented exit {rc}"
    if rc == 1:
        return "exit 1"
    if not re.search(rf"^{re.escape(tool)}: error: \S", err, re.M):
        return "no error line"
    left = [o for o in outputs if os.path.exists(o) or os.path.exists(o + ".tmp")]
    if left:
        return "partial output: " + ", ".join(left)
    return None


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--bin", required=True)
    parser.add_argument("--src", required=True)
    parser.add_argument("--work", required=True)
    parser.add_argument("--shared", default="")
    parser.add_argument("--mutants", type=int, default=5000)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=30)
    parser.add_argument("--memory_mb", type=int, default=4096)
    parser.add_argument("--kinds", default="", help="comma-separated kinds to probe (default: all)")
    parser.add_argument("-o", "--output", default="")
    args = parser.parse_args()
    args.bin, args.src = os.path.abspath(args.bin), os.path.abspath(args.src)
    if not os.path.isfile(os.path.join(args.bin, "csi-inspect")) or args.mutants < 1:
        print(f"probe_values: error: no csi-inspect in '{args.bin}' or --mutants {args.mutants} < 1", file=sys.stderr)
        print("hint: build first (make build) and pass --bin build/bin", file=sys.stderr)
        return 2
    work = os.path.abspath(args.work)
    os.makedirs(work, exist_ok=True)
    kinds = prepare(args, work)
    if args.kinds:
        wanted = set(args.kinds.split(","))
        unknown = wanted - {k.name for k in kinds}
        if unknown:
            print(f"probe_values: error: unknown --kinds {sorted(unknown)}", file=sys.stderr)
            print(f"hint: the kinds are {', '.join(k.name for k in kinds)}", file=sys.stderr)
            return 2
        kinds = [k for k in kinds if k.name in wanted]
    rng = random.Random(args.seed)
    # A tool writes nothing but its outputs: a new file in the working directory (MuJoCo's
    # MUJOCO_LOG.TXT was one) is a finding.
    cwd_before = set(os.listdir(args.src))
    counts = {k.name: {"mutants": 0, "runs": 0, "accepted": 0, "refused": {}, "findings": 0} for k in kinds}
    findings = []
    started = time.time()
    for n in range(args.mutants):
        kind = kinds[n % len(kinds)]
        case = os.path.join(work, f"m{n % 2}")  # two slots: the last mutant stays to look at
        shutil.rmtree(case, ignore_errors=True)
        os.makedirs(case)
        path = os.path.join(case, "input" + kind.suffix)
        if kind.name == "urdf":
            path = os.path.join(case, "bruce.urdf")
        elif kind.name == "robot_yaml":
            path = os.path.join(case, "bruce.yaml")
        with open(kind.base, "rb") as f:
            data = f.read()
        with open(path, "wb") as f:
            f.write(kind.mutate(data, rng))
        if kind.setup:
            kind.setup(path)
        counts[kind.name]["mutants"] += 1
        for template in kind.commands:
            out = os.path.join(case, "out")
            command = [t.format(input=path, out=out, dir=case, stem=path[:-len(".json")] if path.endswith(".pt.json") else path)
                       for t in template]
            outputs = [t.format(input=path, out=out, dir=case, stem="") for t in template if "{out}" in t]
            tool = command[0]
            command = [os.path.join(args.bin, tool)] + command[1:] + ["--log_level", "warning"]
            timed_out = False
            try:
                result = subprocess.run(command, capture_output=True, timeout=args.timeout, preexec_fn=limit(args.memory_mb),
                                        cwd=args.src)
            except subprocess.TimeoutExpired as e:
                timed_out, result = True, e
            counts[kind.name]["runs"] += 1
            verdict = judge(tool, command, result, timed_out, outputs)
            stray = sorted(set(os.listdir(args.src)) - cwd_before)
            if stray and not verdict:
                verdict = "stray file in the working directory: " + ", ".join(stray)
                for name in stray:
                    stray_path = os.path.join(args.src, name)
                    (shutil.rmtree if os.path.isdir(stray_path) else os.remove)(path)
            if verdict:
                counts[kind.name]["findings"] += 1
                kept = os.path.join(work, "findings", f"{len(findings):04d}_{kind.name}{kind.suffix}")
                os.makedirs(os.path.dirname(kept), exist_ok=True)
                shutil.copy(path, kept)
                err = (result.stderr or b"").decode("utf-8", "replace")[-600:]
                findings.append({"kind": kind.name, "verdict": verdict, "command": command, "input": kept, "stderr": err})
                print(f"FINDING {kind.name}: {verdict}: {' '.join(command)}\n  {err.strip().splitlines()[-1] if err.strip() else ''}",
                      flush=True)
            elif result.returncode == 0:
                counts[kind.name]["accepted"] += 1
            else:
                code = str(result.returncode)
                counts[kind.name]["refused"][code] = counts[kind.name]["refused"].get(code, 0) + 1
            for o in outputs:  # a successful run's output goes, so the next run starts clean
                for p in (o, o + ".tmp"):
                    if os.path.isdir(p):
                        shutil.rmtree(p)
                    elif os.path.exists(p):
                        os.remove(p)
    elapsed = time.time() - started
    print(f"{'kind':<20} {'mutants':>7} {'runs':>6} {'accepted':>8} {'refused (exit: count)':<28} {'findings':>8}")
    for name, c in counts.items():
        refused = " ".join(f"{k}:{v}" for k, v in sorted(c["refused"].items()))
        print(f"{name:<20} {c['mutants']:>7} {c['runs']:>6} {c['accepted']:>8} {refused:<28} {c['findings']:>8}")
    total = sum(c["mutants"] for c in counts.values())
    print(f"{total} mutants, {sum(c['runs'] for c in counts.values())} runs, {len(findings)} findings, {elapsed:.0f} s")
    if args.output:
        with open(args.output, "w") as f:
            json.dump({"mutants": total, "seed": args.seed, "timeout_s": args.timeout, "memory_mb": args.memory_mb,
                       "seconds": elapsed, "kinds": counts, "findings": findings}, f, indent=1)
    return 1 if findings else 0


if __name__ == "__main__":
    sys.exit(main())
