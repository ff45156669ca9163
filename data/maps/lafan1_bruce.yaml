# LAFAN1-style BVH (Ubisoft La Forge: Hips, LeftUpLeg, LeftLeg, LeftFoot, LeftToe, Spine..Spine2; centimetres, Y up) -> Westwood BRUCE.
# Units and axes are left out: found from the data (exporters differ: cm or m, Y or Z up).
name: lafan1_bruce
robot: bruce
method: humanoid
source:   # units and axes found from the data (motion/source_frame.h)
  skeleton: lafan1
root:
  position: [LeftUpLeg, RightUpLeg]   # the hip centre
  left: [[LeftUpLeg, RightUpLeg]]
  up: [Hips, Spine2]
  offset: [-0.029, 0, 0.040]   # BRUCE's base origin from its hip centre (root frame)
scale:
  source: [LeftUpLeg, LeftLeg, LeftFoot]
  robot: [hip_pitch_link_l, knee_pitch_link_l, ankle_pitch_link_l]
keypoints:
  - {link: hip_pitch_link_l, source: LeftUpLeg, weight: 1.0}
  - {link: knee_pitch_link_l, source: LeftLeg, parent: LeftUpLeg, weight: 1.0}
  - {link: ankle_pitch_link_l, source: LeftFoot, parent: LeftLeg, weight: 1.5}
  - {link: ankle_pitch_link_l, offset: [0.055, 0, -0.02], source: LeftToe, parent: LeftFoot, weight: 0.7}
  - {link: hip_pitch_link_r, source: RightUpLeg, weight: 1.0}
  - {link: knee_pitch_link_r, source: RightLeg, parent: RightUpLeg, weight: 1.0}
  - {link: ankle_pitch_link_r, source: RightFoot, parent: RightLeg, weight: 1.5}
  - {link: ankle_pitch_link_r, offset: [0.055, 0, -0.02], source: RightToe, parent: RightFoot, weight: 0.7}
floor_joints: [LeftToe_end, RightToe_end, LeftFoot, RightFoot]
feet: [[LeftFoot, LeftToe], [RightFoot, RightToe]]   # [ankle, toe]: toes point forward (mirror gate)
