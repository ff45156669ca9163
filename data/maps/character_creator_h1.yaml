# CMU mocap on the Reallusion Character Creator rig (CC_Base_*), centimetres -> Unitree H1.
# Keypoints: robot link (+ offset in the link frame, m) <- source joint; weights per metre.
name: character_creator_h1
robot: h1
method: humanoid
source:   # units and axes found from the data (motion/source_frame.h)
  skeleton: character_creator
root:
  position: [CC_Base_L_Thigh, CC_Base_R_Thigh]   # the hip centre
  left: [[CC_Base_L_Thigh, CC_Base_R_Thigh]]
  up: [CC_Base_Pelvis, CC_Base_Spine02]
  offset: [-0.039, 0, 0.174]   # H1's pelvis origin from its hip centre (root frame)
scale:
  source: [CC_Base_L_Thigh, CC_Base_L_Calf, CC_Base_L_Foot]
  robot: [left_hip_pitch_link, left_knee_link, left_ankle_link]
keypoints:
  - {link: left_hip_pitch_link, source: CC_Base_L_Thigh, weight: 1.0}
  - {link: left_knee_link, source: CC_Base_L_Calf, parent: CC_Base_L_Thigh, weight: 1.0}
  - {link: left_ankle_link, source: CC_Base_L_Foot, parent: CC_Base_L_Calf, weight: 1.5}
  - {link: left_ankle_link, offset: [0.12, 0, -0.045], source: CC_Base_L_ToeBase, parent: CC_Base_L_Foot, weight: 0.7}
  - {link: left_shoulder_roll_link, source: CC_Base_L_Upperarm, weight: 0.5}
  - {link: left_elbow_link, source: CC_Base_L_Forearm, parent: CC_Base_L_Upperarm, weight: 0.5}
  - {link: left_elbow_link, offset: [0.26, 0, -0.015], source: CC_Base_L_Hand, parent: CC_Base_L_Forearm, weight: 0.5}
  - {link: right_hip_pitch_link, source: CC_Base_R_Thigh, weight: 1.0}
  - {link: right_knee_link, source: CC_Base_R_Calf, parent: CC_Base_R_Thigh, weight: 1.0}
  - {link: right_ankle_link, source: CC_Base_R_Foot, parent: CC_Base_R_Calf, weight: 1.5}
  - {link: right_ankle_link, offset: [0.12, 0, -0.045], source: CC_Base_R_ToeBase, parent: CC_Base_R_Foot, weight: 0.7}
  - {link: right_shoulder_roll_link, source: CC_Base_R_Upperarm, weight: 0.5}
  - {link: right_elbow_link, source: CC_Base_R_Forearm, parent: CC_Base_R_Upperarm, weight: 0.5}
  - {link: right_elbow_link, offset: [0.26, 0, -0.015], source: CC_Base_R_Hand, parent: CC_Base_R_Forearm, weight: 0.5}
  - {link: torso_link, offset: [0.03, 0, 0.62], source: CC_Base_Head, weight: 0.3}
floor_joints: [CC_Base_L_MidToe1, CC_Base_R_MidToe1, CC_Base_L_Foot, CC_Base_R_Foot]
feet: [[CC_Base_L_Foot, CC_Base_L_ToeBase], [CC_Base_R_Foot, CC_Base_R_ToeBase]]   # [ankle, toe]: toes point forward (mirror gate)
