# CMU mocap on the Reallusion Character Creator rig (CC_Base_*), centimetres -> Westwood BRUCE (legs only: the arms are not mapped).
name: character_creator_bruce
robot: bruce
method: humanoid
source:   # units and axes found from the data (motion/source_frame.h)
  skeleton: character_creator
root:
  position: [CC_Base_L_Thigh, CC_Base_R_Thigh]   # the hip centre
  left: [[CC_Base_L_Thigh, CC_Base_R_Thigh]]
  up: [CC_Base_Pelvis, CC_Base_Spine02]
  offset: [-0.029, 0, 0.040]   # BRUCE's base origin from its hip centre (root frame)
scale:
  source: [CC_Base_L_Thigh, CC_Base_L_Calf, CC_Base_L_Foot]
  robot: [hip_pitch_link_l, knee_pitch_link_l, ankle_pitch_link_l]
keypoints:
  - {link: hip_pitch_link_l, source: CC_Base_L_Thigh, weight: 1.0}
  - {link: knee_pitch_link_l, source: CC_Base_L_Calf, parent: CC_Base_L_Thigh, weight: 1.0}
  - {link: ankle_pitch_link_l, source: CC_Base_L_Foot, parent: CC_Base_L_Calf, weight: 1.5}
  - {link: ankle_pitch_link_l, offset: [0.055, 0, -0.02], source: CC_Base_L_ToeBase, parent: CC_Base_L_Foot, weight: 0.7}
  - {link: hip_pitch_link_r, source: CC_Base_R_Thigh, weight: 1.0}
  - {link: knee_pitch_link_r, source: CC_Base_R_Calf, parent: CC_Base_R_Thigh, weight: 1.0}
  - {link: ankle_pitch_link_r, source: CC_Base_R_Foot, parent: CC_Base_R_Calf, weight: 1.5}
  - {link: ankle_pitch_link_r, offset: [0.055, 0, -0.02], source: CC_Base_R_ToeBase, parent: CC_Base_R_Foot, weight: 0.7}
floor_joints: [CC_Base_L_MidToe1, CC_Base_R_MidToe1, CC_Base_L_Foot, CC_Base_R_Foot]
feet: [[CC_Base_L_Foot, CC_Base_L_ToeBase], [CC_Base_R_Foot, CC_Base_R_ToeBase]]   # [ankle, toe]: toes point forward (mirror gate)
