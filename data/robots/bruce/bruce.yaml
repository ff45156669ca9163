# Westwood BRUCE, legs only (10 DoF). Pitch axes point to -y as on the real robot, so knee
# flexion is negative. Angles in rad; mirror map as in h1.yaml.
name: bruce
urdf: bruce.urdf
floating_base: true
base_height: 0.438
joints:
  - {name: hip_yaw_l, kp: 30, kd: 0.6, torque_limit: 10, default: 0, mirror: hip_yaw_r, mirror_sign: -1}
  - {name: hip_roll_l, kp: 30, kd: 0.6, torque_limit: 10, default: 0, mirror: hip_roll_r, mirror_sign: -1}
  - {name: hip_pitch_l, kp: 30, kd: 0.6, torque_limit: 15, default: 0.4, mirror: hip_pitch_r, mirror_sign: 1}
  - {name: knee_pitch_l, kp: 30, kd: 0.6, torque_limit: 15, default: -0.8, mirror: knee_pitch_r, mirror_sign: 1}
  - {name: ankle_pitch_l, kp: 30, kd: 0.6, torque_limit: 5, default: 0.4, mirror: ankle_pitch_r, mirror_sign: 1}
  - {name: hip_yaw_r, kp: 30, kd: 0.6, torque_limit: 10, default: 0, mirror: hip_yaw_l, mirror_sign: -1}
  - {name: hip_roll_r, kp: 30, kd: 0.6, torque_limit: 10, default: 0, mirror: hip_roll_l, mirror_sign: -1}
  - {name: hip_pitch_r, kp: 30, kd: 0.6, torque_limit: 15, default: 0.4, mirror: hip_pitch_l, mirror_sign: 1}
  - {name: knee_pitch_r, kp: 30, kd: 0.6, torque_limit: 15, default: -0.8, mirror: knee_pitch_l, mirror_sign: 1}
  - {name: ankle_pitch_r, kp: 30, kd: 0.6, torque_limit: 5, default: 0.4, mirror: ankle_pitch_l, mirror_sign: 1}
end_effectors:
  - {name: left_foot, link: ankle_pitch_link_l, offset: [0.01, 0, -0.025], mirror: right_foot}
  - {name: right_foot, link: ankle_pitch_link_r, offset: [0.01, 0, -0.025], mirror: left_foot}
feet: [left_foot, right_foot]
termination_contacts: [base_link, hip_pitch_link_l, hip_pitch_link_r]
