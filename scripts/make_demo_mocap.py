#!/usr/bin/env python3
"""Writes the demo mocap clips, data/mocap/demo/*.bvh: short procedural motions of distinct
skills on the CMU cgspeed BVH skeleton (joint names and proportions of the 131_*.bvh files, in
their units of 0.056444 m, Y up, facing +Z), so that the shipped maps
data/maps/cmu_cgspeed_bvh_{h1,bruce}.yaml apply. The project ships no third-party mocap; these
are the default input of `make demo`.

Run from the repository root: python3 scripts/make_demo_mocap.py
"""
import math
import os

FPS = 60
UNIT = 0.056444  # metres per BVH unit

# name, parent, offset (units), channel order ("" for end sites)
LEG = "Zrotation Yrotation Xrotation"
ARM = "Zrotation Xrotation Yrotation"  # cgspeed arms use another order: exercised on purpose
JOINTS = [
    ("Hips", None, (0, 0, 0), "ROOT"),
    ("LHipJoint", "Hips", (0, 0, 0), LEG),
    ("LeftHip", "LHipJoint", (1.65, -1.64, 0.72), LEG),
    ("LeftKnee", "LeftHip", (0, -7.29, 0), LEG),
    ("LeftAnkle", "LeftKnee", (0, -6.92, 0), LEG),
    ("LeftToe", "LeftAnkle", (0, -0.86, 2.21), LEG),
    ("EndSite_LeftToe", "LeftToe", (0, 0, 1.15), ""),
    ("RHipJoint", "Hips", (0, 0, 0), LEG),
    ("RightHip", "RHipJoint", (-1.65, -1.64, 0.72), LEG),
    ("RightKnee", "RightHip", (0, -7.29, 0), LEG),
    ("RightAnkle", "RightKnee", (0, -6.92, 0), LEG),
    ("RightToe", "RightAnkle", (0, -0.86, 2.21), LEG),
    ("EndSite_RightToe", "RightToe", (0, 0, 1.15), ""),
    ("lowerback", "Hips", (0, 0.04, 0), LEG),
    ("Chest", "lowerback", (0, 2.06, -0.01), LEG),
    ("Chest2", "Chest", (0, 2.07, 0.02), LEG),
    ("lowerneck", "Chest2", (0, 1.76, 0.03), LEG),
    ("Neck", "lowerneck", (0, 1.7, -0.1), LEG),
    ("Head", "Neck", (0, 1.75, 0.02), LEG),
    ("EndSite_Head", "Head", (0, 1.7, 0), ""),
    ("LeftCollar", "Chest2", (0.3, 1.0, 0.2), LEG),
    ("LeftShoulder", "LeftCollar", (2.9, 0.55, 0.1), ARM),
    ("LeftElbow", "LeftShoulder", (5.1, 0, 0), ARM),
    ("LeftWrist", "LeftElbow", (4.2, 0, 0), ARM),
    ("EndSite_LeftWrist", "LeftWrist", (1.2, 0, 0), ""),
    ("RightCollar", "Chest2", (-0.3, 1.0, 0.2), LEG),
    ("RightShoulder", "RightCollar", (-2.9, 0.55, 0.1), ARM),
    ("RightElbow", "RightShoulder", (-5.1, 0, 0), ARM),
    ("RightWrist", "RightElbow", (-4.2, 0, 0), ARM),
    ("EndSite_RightWrist", "RightWrist", (-1.2, 0, 0), ""),
]
HIP_HEIGHT = 1.64 + 7.29 + 6.92 + 0.86 + 0.3  # units above the floor at rest (toes 0.3 up)


def hierarchy():
    children = {}
    for name, parent, _, _ in JOINTS:
        children.setdefault(parent, []).append(name)
    info = {name: (offset, channels) for name, _, offset, channels in JOINTS}
    lines = ["HIERARCHY"]

    def emit(name, depth):
        offset, channels = info[name]
        pad = "  " * depth
        if channels == "":
            lines.extend([pad + "End Site", pad + "{", pad + "  OFFSET %.4f %.4f %.4f" % offset, pad + "}"])
            return
        if channels == "ROOT":
            lines.append(pad + "ROOT " + name)
        else:
            lines.append(pad + "JOINT " + name)
        lines.append(pad + "{")
        lines.append(pad + "  OFFSET %.4f %.4f %.4f" % offset)
        if channels == "ROOT":
            lines.append(pad + "  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation")
        else:
            lines.append(pad + "  CHANNELS 3 " + channels)
        for child in children.get(name, []):
            emit(child, depth + 1)
        lines.append(pad + "}")

    emit("Hips", 0)
    return lines


ANIMATED = [name for name, _, _, channels in JOINTS if channels]


def frame_values(root_pos, root_rot, rotations):
    """root_pos in metres (Y up), root_rot (z, y, x) degrees, rotations: name -> (x, y, z) deg."""
    values = [p / UNIT for p in root_pos] + list(root_rot)
    for name in ANIMATED[1:]:
        x, y, z = rotations.get(name, (0, 0, 0))
        order = dict(JOINTS_BY_NAME[name])["channels"].split()
        by_axis = {"Xrotation": x, "Yrotation": y, "Zrotation": z}
        values += [by_axis[c] for c in order]
    return values


JOINTS_BY_NAME = {name: {"channels": channels} for name, _, _, channels in JOINTS}
JOINTS_BY_NAME = {k: list(v.items()) for k, v in JOINTS_BY_NAME.items()}

# Arms hang down: from the T pose (arms along +-x) rotate the shoulders about Z.
ARMS_DOWN = {"LeftShoulder": (0, 0, -75), "RightShoulder": (0, 0, 75)}


def stand(t):
    sway = math.sin(2 * math.pi * 0.25 * t)
    rot = dict(ARMS_DOWN)
    rot["lowerback"] = (2 * sway, 0, 1.5 * sway)
    rot["Neck"] = (0, 5 * math.sin(2 * math.pi * 0.15 * t), 0)
    return (0.01 * sway, HIP_HEIGHT * UNIT, 0), (0, 0, 0), rot


def gait(t, hip_amp, knee_amp, speed, bob):
    """A walking cycle at 1 Hz: hips swing, knees flex in swing, arms counter-swing."""
    w = 2 * math.pi * 1.0 * t
    rot = {}
    for side, phase in (("Left", 0.0), ("Right", math.pi)):
        s = math.sin(w + phase)
        rot[side + "Hip"] = (-hip_amp * s, 0, 0)  # negative X swings the leg forward
        rot[side + "Knee"] = (knee_amp * max(0.0, math.sin(w + phase - 0.6)) + 5, 0, 0)
        rot[side + "Ankle"] = (-0.3 * hip_amp * s, 0, 0)
        arm = rot.setdefault(side + "Shoulder", ARMS_DOWN[side + "Shoulder"])
        rot[side + "Shoulder"] = (arm[0], 0.8 * hip_amp * s, arm[2])
        rot[side + "Elbow"] = (0, 15 if side == "Left" else -15, 0)
    height = HIP_HEIGHT * UNIT - 0.01 * (1 - math.cos(2 * w)) * bob
    return (0, height, speed * t), (0, 0, 0), rot


def walk(t):
    return gait(t, 25, 45, 1.0, 1.0)


def march(t):
    w = 2 * math.pi * 0.8 * t
    rot = dict(ARMS_DOWN)
    for side, phase in (("Left", 0.0), ("Right", math.pi)):
        lift = max(0.0, math.sin(w + phase))
        rot[side + "Hip"] = (-70 * lift, 0, 0)
        rot[side + "Knee"] = (90 * lift, 0, 0)
        arm = ARMS_DOWN[side + "Shoulder"]
        rot[side + "Shoulder"] = (arm[0], -35 * max(0.0, math.sin(w + phase + math.pi)), arm[2])
        rot[side + "Elbow"] = (0, 60 if side == "Left" else -60, 0)
    return (0, HIP_HEIGHT * UNIT - 0.02, 0), (0, 0, 0), rot


def wave(t):
    root, _, rot = stand(t)
    # The right arm up beside the head, the forearm waving side to side at 1.5 Hz.
    rot["RightShoulder"] = (0, 0, -70)
    rot["RightElbow"] = (0, 0, -50 + 35 * math.sin(2 * math.pi * 1.5 * t))
    return root, (0, 0, 0), rot


def turn(t):
    root, _, rot = gait(t, 15, 35, 0.0, 0.5)
    return root, (0, 45 * t, 0), rot  # yaw about the vertical at 45 deg/s


def write(name, motion, seconds):
    frames = int(seconds * FPS) + 1
    lines = hierarchy() + ["MOTION", "Frames: %d" % frames, "Frame Time: %.7f" % (1.0 / FPS)]
    for f in range(frames):
        pos, rot_zyx, rot = motion(f / FPS)
        lines.append(" ".join("%.5f" % v for v in frame_values(pos, rot_zyx, rot)))
    path = os.path.join("data", "mocap", "demo", name + ".bvh")
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as out:
        out.write("\n".join(lines) + "\n")
    print("wrote", path)


if __name__ == "__main__":
    for name, motion in (("walk", walk), ("march", march), ("wave", wave), ("stand", stand), ("turn", turn)):
        write(name, motion, 4.0)
