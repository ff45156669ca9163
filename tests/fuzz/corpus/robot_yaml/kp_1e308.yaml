name: x
urdf: x.urdf
joints:
  - {name: j, kp: 1e308, kd: 1, torque_limit: 10}
