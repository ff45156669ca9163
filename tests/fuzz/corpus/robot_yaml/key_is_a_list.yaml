# Unitree AlienGo (12 DoF), legs in URDF order FR, FL, RR, RL. Angles in rad; mirror map as in h1.yaml.
# Feet are the foot-sphere centres (as AMP_for_hardware and motion_imitation report them).
name: aliengo
urdf: aliengo.urdf
floating_base: true
base_height: 1.392
joints:
  - {name: FR_hip_joint, kp: 80, kd: 2, torque_limit: 35.278, default: 0, mirror: FL_hip_joint, mirror_sign: -1}
  - {name: FR_thigh_joint, kp: 80, kd: 2, torque_limit: 35.278, default: 0.8, mirror: FL_thigh_joint, mirror_sign: 1}
  - {name: FR_calf_joint, kp: 805.278, default: 0.8, mirror: RR_thigh_joint, mirror_sign: 1}
  - {name: RL_calf_joint, kp: 80, kd: 2, torque_limit: 44.4, default: -1.5, mirror: RR_calf_joint, mirror_sign: 1}
end_effectors:
  - {name: FR_foot, link: FR_foot, offset: [0, 0, 0], mirror: FL_foot}
  - {name: FL_foot, link: FL_foot, offset: [0, 0, 0], mirror: FR_foot}
  - {[0, 0, 0], mirror: RR_foot}
feet: [FR_foot, FL_foot, RR_foot, RL_foot]
termination_contacts: [trunk, Floating_base: true
bh]
