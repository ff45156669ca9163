# Unitree H1 (no hands), its pelvis mounted in place (fixed base): the learning check. Gains: Unitree's published RL examples, except hip pitch, knee and ankle
# at 600: standing on PD alone needs the legs' series stiffness above m g h (~550 N m/rad), which
# the RL gains (150/200/40) are far from. Torque limits = URDF effort.
# Angles in rad. mirror/mirror_sign: the joint's counterpart under the left/right (sagittal)
# reflection and q_mirror = mirror_sign * q; checked against the geometry by csi-inspect --validate.
name: h1
urdf: h1.urdf
floating_base: false
base_height: 1.034
joints:
  - {name: left_hip_yaw_joint, kp: 150, kd: 2, torque_limit: 200, default: 0, mirror: right_hip_yaw_joint, mirror_sign: -1}
  - {name: left_hip_roll_joint, kp: 150, kd: 2, torque_limit: 200, default: 0, mirror: right_hip_roll_joint, mirror_sign: -1}
  - {name: left_hip_pitch_joint, kp: 600, kd: 8, torque_limit: 200, default: -0.1, mirror: right_hip_pitch_joint, mirror_sign: 1}
  - {name: left_knee_joint, kp: 600, kd: 8, torque_limit: 300, default: 0.3, mirror: right_knee_joint, mirror_sign: 1}
  - {name: left_ankle_joint, kp: 600, kd: 8, torque_limit: 40, default: -0.2, mirror: right_ankle_joint, mirror_sign: 1}
  - {name: right_hip_yaw_joint, kp: 150, kd: 2, torque_limit: 200, default: 0, mirror: left_hip_yaw_joint, mirror_sign: -1}
  - {name: right_hip_roll_joint, kp: 150, kd: 2, torque_limit: 200, default: 0, mirror: left_hip_roll_joint, mirror_sign: -1}
  - {name: right_hip_pitch_joint, kp: 600, kd: 8, torque_limit: 200, default: -0.1, mirror: left_hip_pitch_joint, mirror_sign: 1}
  - {name: right_knee_joint, kp: 600, kd: 8, torque_limit: 300, default: 0.3, mirror: left_knee_joint, mirror_sign: 1}
  - {name: right_ankle_joint, kp: 600, kd: 8, torque_limit: 40, default: -0.2, mirror: left_ankle_joint, mirror_sign: 1}
  - {name: torso_joint, kp: 300, kd: 6, torque_limit: 200, default: 0, mirror: torso_joint, mirror_sign: -1}
  - {name: left_shoulder_pitch_joint, kp: 150, kd: 2, torque_limit: 40, default: 0, mirror: right_shoulder_pitch_joint, mirror_sign: 1}
  - {name: left_shoulder_roll_joint, kp: 150, kd: 2, torque_limit: 40, default: 0, mirror: right_shoulder_roll_joint, mirror_sign: -1}
  - {name: left_shoulder_yaw_joint, kp: 150, kd: 2, torque_limit: 18, default: 0, mirror: right_shoulder_yaw_joint, mirror_sign: -1}
  - {name: left_elbow_joint, kp: 100, kd: 2, torque_limit: 18, default: 0, mirror: right_elbow_joint, mirror_sign: 1}
  - {name: right_shoulder_pitch_joint, kp: 150, kd: 2, torque_limit: 40, default: 0, mirror: left_shoulder_pitch_joint, mirror_sign: 1}
  - {name: right_shoulder_roll_joint, kp: 150, kd: 2, torque_limit: 40, default: 0, mirror: left_shoulder_roll_joint, mirror_sign: -1}
  - {name: right_shoulder_yaw_joint, kp: 150, kd: 2, torque_limit: 18, default: 0, mirror: left_shoulder_yaw_joint, mirror_sign: -1}
  - {name: right_elbow_joint, kp: 100, kd: 2, torque_limit: 18, default: 0, mirror: left_elbow_joint, mirror_sign: 1}
end_effectors:
  - {name: left_foot, link: left_ankle_link, offset: [0.03, 0, -0.07], mirror: right_foot}
  - {name: right_foot, link: right_ankle_link, offset: [0.03, 0, -0.07], mirror: left_foot}
  - {name: left_hand, link: left_elbow_link, offset: [0.28, 0, -0.015], mirror: right_hand}
  - {name: right_hand, link: right_elbow_link, offset: [0.28, 0, -0.015], mirror: left_hand}
  - {name: head, link: torso_link, offset: [0.03, 0, 0.68]}
feet: [left_foot, right_foot]
termination_contacts: [pelvis, torso_link, left_hip_pitch_link, right_hip_pitch_link, left_knee_link, right_knee_link,
                       left_shoulder_yaw_link, right_shoulder_yaw_link, left_elbow_link, right_elbow_link]
