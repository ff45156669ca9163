action:
  offset: joints[].default_position
  scale: 1
control:
  pd_law: tau = clamp(kp (target - q) - kd qd, -torque_limit, torque_limit)
  pd_rate_hz: 200
  pd_steps_per_policy_step: 4
  physics_dt: 0.0050000000000000001
  policy_rate_hz: 50
format: csi-deploy
format_version: 1
joints:
  - default_position: 0
    kd: 2
    kp: 150
    name: left_hip_yaw_joint
    torque_limit: 200
  - default_position: 0
    kd: 2
    kp: 150
    name: left_hip_roll_joint
    torque_limit: 200
  - default_position: -0.10000000000000001
    kd: 8
    kp: 600
    name: left_hip_pitch_joint
    torque_limit: 200
  - default_position: 0.29999999999999999
    kd: 8
    kp: 600
    name: left_knee_joint
    torque_limit: 300
  - default_position: -0.20000000000000001
    kd: 8
    kp: 600
    name: left_ankle_joint
    torque_limit: 40
  - default_position: 0
    kd: 2
    kp: 150
    name: right_hip_yaw_joint
    torque_limit: 200
  - default_position: 0
    kd: 2
    kp: 150
    name: right_hip_roll_joint
    torque_limit: 200
  - default_position: -0.10000000000000001
    kd: 8
    kp: 600
    name: right_hip_pitch_joint
    torque_limit: 200
  - default_position: 0.29999999999999999
    kd: 8
    kp: 600
    name: right_knee_joint
    torque_limit: 300
  - default_position: -0.20000000000000001
    kd: 8
    kp: 600
    name: right_ankle_joint
    torque_limit: 40
  - default_position: 0
    kd: 6
    kp: 300
    name: torso_joint
    torque_limit: 200
  - default_position: 0
    kd: 2
    kp: 150
    name: left_shoulder_pitch_joint
    torque_limit: 40
  - default_position: 0
    kd: 2
    kp: 150
    name: left_shoulder_roll_joint
    torque_limit: 40
  - default_position: 0
    kd: 2
    kp: 150
    name: left_shoulder_yaw_joint
    torque_limit: 18
  - default_position: 0
    kd: 2
    kp: 100
    name: left_elbow_joint
    torque_limit: 18
  - default_position: 0
    kd: 2
    kp: 150
    name: right_shoulder_pitch_joint
    torque_limit: 40
  - default_position: 0
    kd: 2
    kp: 150
    name: right_shoulder_roll_joint
    torque_limit: 40
  - default_position: 0
    kd: 2
    kp: 150
    name: right_shoulder_yaw_joint
    torque_limit: 18
  - default_position: 0
    kd: 2
    kp: 100
    name: right_elbow_joint
    torque_limit: 18
observation:
  fields:
    - description: the graph's `action` output of the previous control step (0 at the start)
      frame: joint order
      name: previous_action
      offset: 0
      size: 19
      units: action
    - description: root velocity; x forward, y left, z up
      frame: heading (root yaw about world z)
      name: root_linear_velocity
      offset: 19
      size: 3
      units: m/s
    - description: root angular velocity; z is the yaw rate
      frame: heading (root yaw about world z)
      name: root_angular_velocity
      offset: 22
      size: 3
      units: rad/s
    - description: world (0, 0, -1) expressed in the root frame
      frame: root
      name: projected_gravity
      offset: 25
      size: 3
      units: unit vector
    - description: measured joint positions
      frame: joint order
      name: joint_positions
      offset: 28
      size: 19
      units: rad (m for prismatic)
    - description: measured joint velocities
      frame: joint order
      name: joint_velocities
      offset: 47
      size: 19
      units: rad/s (m/s for prismatic)
  size: 66
policy:
  file: policy.onnx
  format: onnx
  inputs:
    - description: raw observation (observation.fields); the normaliser is inside the graph
      dtype: float32
      name: observation
      shape: [batch, 66]
    - description: one-hot row of the commanded skill (skills[].index)
      dtype: float32
      name: skill
      shape: [batch, 3]
  outputs:
    - description: mean action; the next observation's previous_action
      dtype: float32
      name: action
      shape: [batch, 19]
    - description: PD position targets = default_position + action.scale * action, joint order
      dtype: float32
      name: joint_targets
      shape: [batch, 19]
producer:
  checkpoint: out/demo/check_h1/csi/run/checkpoint_400.pt
  dataset: out/demo/datasets/check_h1.npz
  env_steps: 1638400
  git_commit: 1656c02ad2fd
  iteration: 400
  method: csi
  tool: csi-export
  trained_by:
    git_commit: 1656c02ad2fd
    options:
      action_scale: 1
      action_std_fixed: 0
      action_std_floor: 0
      adjust_ratio: 0
      blind_policy: false
      checkpoint_every: 50
      clip: 0.20000000000000001
      dataset: out/demo/datasets/check_h1.npz
      desired_kl: 0
      desired_kl_start: 0
      device: cpu
      discriminator_batch: 512
      discriminator_history: repeat
      discriminator_states: 2
      discriminator_updates: 1
      dr_friction: []
      dr_gain_scale: []
      dr_max_delay_steps: 0
      dr_motor_strength: []
      dr_observation_noise: []
      dr_push_interval_s: 0
      dr_push_velocity: 0
      entropy_coefficient: 0
      epochs: 5
      estimator_free: false
      eval_steps: 150
      eval_trajectories: 0
      gain_scale: 1
      gamma: 0.94999999999999996
      horizon: 32
      init: ""
      iterations: 400
      lambda: 0.94999999999999996
      learning_rate: 0.00020000000000000001
      matched_start_probability: 0
      max_episode_steps: 300
      method: csi
      minibatch_size: 1024
      num_envs: 128
      penalty_ramp_iterations: 0
      penalty_ramp_start: 0
      reference_start_probability: 0.69999999999999996
      replay_size: 1000000
      resume: false
      robot: data/robots/h1/h1_fixed.yaml
      run_dir: out/demo/check_h1/csi/run.tmp
      seed: 1
      skill_velocity_fade_iterations: 0
      skill_velocity_fade_start: 0
      skill_velocity_floor: 0
      skill_velocity_floor_start: 0
      skill_velocity_kernel: gaussian
      skill_velocity_width: 1
      skill_velocity_yaw_width: 1
      style_termination_reward: 0
      style_termination_steps: 0
      threads: 1
      tracking_fade_iterations: 0
      tracking_fade_start: 0
      w_action_rate: 0
      w_energy: 0
      w_joint_velocity: 0
      w_skill_velocity: 0
      w_style: 1
      w_torque: 0
      w_tracking: 0
      w_weight_decay: 0.0001
    tool: csi-train
    version: 0.1.0
  version: 0.1.0
robot:
  base_height: 1.034
  config: data/robots/h1/h1_fixed.yaml
  floating_base: false
  name: h1
  urdf: data/robots/h1/h1.urdf
simulation:
  armature: 0.01
  engine: bullet
  friction: 1
  randomization:
    friction: [0, 0]
    gain_scale: [1, 1]
    max_delay_steps: 0
    motor_strength: [1, 1]
    observation_noise:
      {}
    push_interval_s: 0
    push_velocity: 0
  self_collision: false
  start_height: 1.0389999999999999
skill_input: one_hot
skills:
  - captions: [wave hello with the right hand, greet someone by waving the right arm]
    index: 0
    name: Wave Right Hand
  - captions: [wave hello with the left hand, greet someone by waving the left arm]
    index: 1
    name: Wave Left Hand
  - captions: [stand still, stay idle in place]
    index: 2
    name: Stand Still
