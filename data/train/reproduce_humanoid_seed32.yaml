# A frozen copy of the settings of the humanoid check's run that passed on seed 32 (session 26):
# make reproduce-humanoid-seed32 replays it bit for bit (one thread). A replay, not the recipe
# under test: that is data/train/check_humanoid.yaml, judged over its fresh seeds.
num_envs: 256
horizon: 32
iterations: 4000
minibatch_size: 1024
learning_rate: 2.0e-4
desired_kl: 0.01
desired_kl_start: 1200
entropy_coefficient: 0.01
gamma: 0.99
discriminator_updates: 1
discriminator_states: 25
replay_size: 200000
w_style: 1.0
w_joint_velocity: -1.0e-4
w_energy: -2.0e-5
w_action_rate: -1.0e-2
w_torque: -1.0e-4
penalty_ramp_start: 600
penalty_ramp_iterations: 600
w_skill_velocity: 0.5
skill_velocity_kernel: laplace
skill_velocity_fade_start: 1200
skill_velocity_fade_iterations: 1200
skill_velocity_floor: 0.4
skill_velocity_floor_start: 2400
checkpoint_every: 100
eval_trajectories: 120
eval_steps: 200
threads: 1
seed: 32
