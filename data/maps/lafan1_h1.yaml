# LAFAN1-style BVH (Ubisoft La Forge: Hips, LeftUpLeg, LeftLeg, LeftFoot, LeftToe, Spine..Spine2; centimetres, Y up) -> Unitree H1.
# Units and axes are left out: found from the data (exporters differ: cm or m, Y or Z up).
# Keypoints: robot link (+ offset in the link frame, m) <- source joint; weights per metre.
name: lafan1_h1
robot: h1
method: humanoid
source:   # units and axes found from the data (motion/source_frame.h)
  skeleton: lafan1
root:
  position: [LeftUpLeg, RightUpLeg]   # the hip centre
  left: [[LeftUpLeg, RightUpLeg]]
  up: [Hips, Spine2]
  offset: [-0.039, 0, 0.174]   # H1's pelvis origin from its hip centre (root frame)
scale:
  source: [LeftUpLeg, LeftLeg, LeftFoot]
  robot: [left_hip_pitch_link, left_knee_link, left_ankle_link]
keypoints:
  - {link: left_hip_pitch_link, source: LeftUpLeg, weight: 1.0}
  - {link: left_knee_link, source: LeftLeg, parent: LeftUpLeg, weight: 1.0}
  - {link: left_ankle_link, source: LeftFoot, parent: LeftLeg, weight: 1.5}
  - {link: left_ankle_link, offset: [0.12, 0, -0.045], source: LeftToe, parent: LeftFoot, weight: 0.7}
  - {link: left_shoulder_roll_link, source: LeftArm, weight: 0.5}
  - {link: left_elbow_link, source: LeftForeArm, parent: LeftArm, weight: 0.5}
  - {link: left_elbow_link, offset: [0.26, 0, -0.015], source: LeftHand, parent: LeftForeArm, weight: 0.5}
  - {link: right_hip_pitch_link, source: RightUpLeg, weight: 1.0}
  - {link: right_knee_link, source: RightLeg, parent: RightUpLeg, weight: 1.0}
  - {link: right_ankle_link, source: RightFoot, parent: RightLeg, weight: 1.5}
  - {link: right_ankle_link, offset: [0.12, 0, -0.045], source: RightToe, parent: RightFoot, weight: 0.7}
  - {link: right_shoulder_roll_link, source: RightArm, weight: 0.5}
  - {link: right_elbow_link, source: RightForeArm, parent: RightArm, weight: 0.5}
  - {link: right_elbow_link, offset: [0.26, 0, -0.015], source: RightHand, parent: RightForeArm, weight: 0.5}
  - {link: torso_link, offset: [0.03, 0, 0.62], source: Head, weight: 0.3}
floor_joints: [LeftToe_end, RightToe_end, LeftFoot, RightFoot]
feet: [[LeftFoot, LeftToe], [RightFoot, RightToe]]   # [ankle, toe]: toes point forward (mirror gate)
