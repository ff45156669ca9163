# CMU mocap in the MotionBuilder-friendly naming (LeftUpLeg, LeftLeg, LeftFoot, LeftToeBase): the IsaacGymEnvs
# FBX export and the cgspeed MotionBuilder BVH release -> Westwood BRUCE (legs only: the arms are not mapped).
name: cmu_fbx_bruce
robot: bruce
method: humanoid
source:   # units and axes found from the data (motion/source_frame.h)
  skeleton: cmu_motionbuilder
root:
  position: [LeftUpLeg, RightUpLeg]   # the hip centre
  left: [[LeftUpLeg, RightUpLeg]]
  up: [Hips, Spine1]
  offset: [-0.029, 0, 0.040]   # BRUCE's base origin from its hip centre (root frame)
scale:
  source: [LeftUpLeg, LeftLeg, LeftFoot]
  robot: [hip_pitch_link_l, knee_pitch_link_l, ankle_pitch_link_l]
keypoints:
  - {link: hip_pitch_link_l, source: LeftUpLeg, weight: 1.0}
  - {link: knee_pitch_link_l, source: LeftLeg, parent: LeftUpLeg, weight: 1.0}
  - {link: ankle_pitch_link_l, source: LeftFoot, parent: LeftLeg, weight: 1.5}
  - {link: ankle_pitch_link_l, offset: [0.055, 0, -0.02], source: LeftToeBase, parent: LeftFoot, weight: 0.7}
  - {link: hip_pitch_link_r, source: RightUpLeg, weight: 1.0}
  - {link: knee_pitch_link_r, source: RightLeg, parent: RightUpLeg, weight: 1.0}
  - {link: ankle_pitch_link_r, source: RightFoot, parent: RightLeg, weight: 1.5}
  - {link: ankle_pitch_link_r, offset: [0.055, 0, -0.02], source: RightToeBase, parent: RightFoot, weight: 0.7}
floor_joints: [LeftToeBase_end, RightToeBase_end, LeftFoot, RightFoot]
feet: [[LeftFoot, LeftToeBase], [RightFoot, RightToeBase]]   # [ankle, toe]: toes point forward (mirror gate)
