# Unitree AlienGo (12 DoF), legs in URDF order FR, FL, RR, RL. Angles in rad; mirror map as in h1.yaml.
# Feet are the foot-sphere centres (as AMP_for_hardware and motion_imitation report them).
name: aliengo
urdf: aliengo.urdf
floating_base: true
base_height: 0.392
joints:
  - {name: FR_hip_joint, kp: 80, kd: 2, torque_limit: 35.278, default: 0, mirror: FL_hip_joint, mirror_sign: -1}
  - {name: FR_thigh_joint, kp: 80, kd: 2, torque_limit: 35.278, default: 0.8, mirror: FL_thigh_joint, mirror_sign: 1}
  - {name: FR_calf_joint, kp: 80, kd: 2, torque_limit: 44.4, default: -1.5, mirror: FL_calf_joint, mirror_sign: 1}
  - {name: FL_hip_joint, kp: 80, kd: 2, torque_limit: 35.278, default: 0, mirror: FR_hip_joint, mirror_sign: -1}
  - {name: FL_thigh_joint, kp: 80, kd: 2, torque_limit: 35.278, default: 0.8, mirror: FR_thigh_joint, mirror_sign: 1}
  - {name: FL_calf_joint, kp: 80, kd: 2, torque_limit: 44.4, default: -1.5, mirror: FR_calf_joint, mirror_sign: 1}
  - {name: RR_hip_joint, kp: 80, kd: 2, torque_limit: 35.278, default: 0, mirror: RL_hip_joint, mirror_sign: -1}
  - {name: RR_thigh_joint, kp: 80, kd: 2, torque_limit: 35.278, default: 0.8, mirror: RL_thigh_joint, mirror_sign: 1}
  - {name: RR_calf_joint, kp: 80, kd: 2, torque_limit: 44.4, default: -1.5, mirror: RL_calf_joint, mirror_sign: 1}
  - {name: RL_hip_joint, kp: 80, kd: 2, torque_limit: 35.278, default: 0, mirror: RR_hip_joint, mirror_sign: -1}
  - {name: RL_thigh_joint, kp: 80, kd: 2, torque_limit: 35.278, default: 0.8, mirror: RR_thigh_joint, mirror_sign: 1}
  - {name: RL_calf_joint, kp: 80, kd: 2, torque_limit: 44.4, default: -1.5, mirror: RR_calf_joint, mirror_sign: 1}
end_effectors:
  - {name: FR_foot, link: FR_foot, offset: [0, 0, 0], mirror: FL_foot}
  - {name: FL_foot, link: FL_foot, offset: [0, 0, 0], mirror: FR_foot}
  - {name: RR_foot, link: RR_foot, offset: [0, 0, 0], mirror: RL_foot}
  - {name: RL_foot, link: RL_foot, offset: [0, 0, 0], mirror: RR_foot}
feet: [FR_foot, FL_foot, RR_foot, RL_foot]
termination_contacts: [trunk, FR_hip, FL_hip, RR_hip, RL_hip, FR_thigh, FL_thigh, RR_thigh, RL_thigh]
