action:
  offset: joints[].default_position
  scale: 1
control:
  pd_law: tau = clamp(kp (target - q) - kd qd, -torque_limit, torque_limit)
  pd_rate_hz: 200
  pd_steps_per_policy_step: 4
  physics_dt: 1e-308
  policy_rate_hz: 50
format: csi-deploy
format_version: 1
joints:
  - default_position: 0
    kd: 2
    kp: 80
    name: FR_hip_joint
    torque_limit: 35.277999999999999
  - default_position: 0.80000000000000004
    kd: 2
    kp: 80
    name: FR_thigh_joint
    torque_limit: 35.277999999999999
  - default_position: -1.5
    kd: 2
    kp: 80
    name: FR_calf_joint
    torque_limit: 44.399999999999999
  - default_position: 0
    kd: 2
    kp: 80
    name: FL_hip_joint
    torque_limit: 35.277999999999999
  - default_position: 0.80000000000000004
    kd: 2
    kp: 80
    name: FL_thigh_joint
    torque_limit: 35.277999999999999
  - default_position: -1.5
    kd: 2
    kp: 80
    name: FL_calf_joint
    torque_limit: 44.399999999999999
  - default_position: 0
    kd: 2
    kp: 80
    name: RR_hip_joint
    torque_limit: 35.277999999999999
  - default_position: 0.80000000000000004
    kd: 2
    kp: 80
    name: RR_thigh_joint
    torque_limit: 35.277999999999999
  - default_position: -1.5
    kd: 2
    kp: 80
    name: RR_calf_joint
    torque_limit: 44.399999999999999
  - default_position: 0
    kd: 2
    kp: 80
    name: RL_hip_joint
    torque_limit: 35.277999999999999
  - default_position: 0.80000000000000004
    kd: 2
    kp: 80
    name: RL_thigh_joint
    torque_limit: 35.277999999999999
  - default_position: -1.5
    kd: 2
    kp: 80
    name: RL_calf_joint
    torque_limit: 44.399999999999999
observation:
  fields:
    - description: the graph's `action` output of the previous control step (0 at the start)
      frame: joint order
      name: previous_action
      offset: 0
      size: 12
      units: action
    - description: root velocity; x forward, y left, z up
      frame: heading (root yaw about world z)
      name: root_linear_velocity
      offset: 12
      size: 3
      units: m/s
    - description: root angular velocity; z is the yaw rate
      frame: heading (root yaw about world z)
      name: root_angular_velocity
      offset: 15
      size: 3
      units: rad/s
    - description: world (0, 0, -1) expressed in the root frame
      frame: root
      name: projected_gravity
      offset: 18
      size: 3
      units: unit vector
    - description: measured joint positions
      frame: joint order
      name: joint_positions
      offset: 21
      size: 12
      units: rad (m for prismatic)
    - description: measured joint velocities
      frame: joint order
      name: joint_velocities
      offset: 33
      size: 12
      units: rad/s (m/s for prismatic)
  size: 45
policy:
  file: policy.onnx
  format: onnx
  inputs:
    - description: raw observation (observation.fields); the normaliser is inside the graph
      dtype: float32
      name: observation
      shape: [batch, 45]
    - description: one-hot row of the commanded skill (skills[].index)
      dtype: float32
      name: skill
      shape: [batch, 6]
  outputs:
    - description: mean action; the next observation's previous_action
      dtype: float32
      name: action
      shape: [batch, 12]
    - description: PD position targets = default_position + action.scale * action, joint order
      dtype: float32
      name: joint_targets
      shape: [batch, 12]
producer:
  checkpoint: out/models-train/aliengo_gaits/csi/run/checkpoint_best.pt
  dataset: /work/runs/aliengo_dataset.npz
  env_steps: 18841600
  git_commit: d1bbfebc1c39
  iteration: 2300
  method: csi
  tool: csi-export
  trained_by:
    git_commit: 43598b3f7e90
    options:
      action_scale: 1
      action_std_fixed: 0
      action_std_floor: 0
      adjust_ratio: 0
      blind_policy: false
      checkpoint_every: 50
      clip: 0.20000000000000001
      dataset: /work/runs/aliengo_dataset.npz
      desired_kl: 0.01
      desired_kl_start: 0
      device: cpu
      discriminator_batch: 1024
      discriminator_history: reference
      discriminator_states: 10
      discriminator_updates: 8
      entropy_coefficient: 0
      epochs: 5
      eval_steps: 200
      eval_trajectories: 60
      gain_scale: 1
      gamma: 0.94999999999999996
      horizon: 32
      iterations: 2441
      lambda: 0.94999999999999996
      learning_rate: 0.00020000000000000001
      matched_start_probability: 0
      max_episode_steps: 300
      method: csi
      minibatch_size: 1024
      num_envs: 256
      penalty_ramp_iterations: 300
      penalty_ramp_start: 300
      reference_start_probability: 0.69999999999999996
      replay_size: 200000
      resume: true
      robot: ""
      run_dir: /work/runs/a61_r1_quarter_velocity_k10
      seed: 61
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
      w_action_rate: -0.01
      w_energy: -2.0000000000000002e-05
      w_joint_velocity: -0.0001
      w_skill_velocity: 0.25
      w_style: 1
      w_torque: -0.0001
      w_tracking: 0
      w_weight_decay: 0.0001
    tool: csi-train
    version: 0.1.0
  version: 0.1.0
robot:
  base_height: 0.39200000000000002
  config: data/robots/aliengo/aliengo.yaml
  floating_base: true
  name: aliengo
  urdf: data/robots/aliengo/aliengo.urdf
simulation:
  armature: 0.01
  engine: bullet
  friction: 1
  randomization:
    {}
  self_collision: false
  start_height: 0.39700000000000002
skill_input: one_hot
skills:
  - captions: [trot, move diagonal legs together]
    index: 0
    name: Trot
  - captions: [pace, move both legs of a side together]
    index: 1
    name: Pace
  - captions: [canter, run with a three-beat gait]
    index: 2
    name: Canter
  - captions: [turn left, walk in a circle to the left]
    index: 3
    name: Turn Left
  - captions: [turn right, walk in a circle to the right]
    index: 4
    name: Turn Right
  - captions: [trot backward, walk backwards]
    index: 5
    name: Trot Backward
