# The paper's training settings (its hyper-parameter table), as `csi-train --config` reads them:
#   csi-train --config data/train/paper.yaml --dataset D.npz -o runs/x --iterations 15259
# These are csi-train's defaults; the file names every one so a run can start from a copy.
# Command-line options override the file.
method: csi
num_envs: 4096
horizon: 32
learning_rate: 5.0e-5
gamma: 0.95
lambda: 0.95
clip: 0.2
epochs: 5
minibatch_size: 32768
discriminator_batch: 512
discriminator_updates: 4
replay_size: 1000000
w_style: 1.0
w_joint_velocity: -1.0e-4
w_energy: -2.0e-5
w_action_rate: -1.0e-2
w_torque: -1.0e-4
max_episode_steps: 300
checkpoint_every: 100
seed: 1
# Ours, not the paper's table: the penalty ramp. With the paper's weights the energy and
# torque penalties cost about 0.13 a step against a style reward of about 0.01 in the first
# iterations, and standing still wins (the H1 learning check's probes); off for the first
# 1000 iterations (134M steps at 4096 x 32) and rising to full weight over the next 2000, the
# style reward shapes the motion first and the penalties hold for the remaining 80 % of the
# 15259 iterations. No skill-velocity warm start (w_skill_velocity 0): the paper's objective.
penalty_ramp_start: 1000
penalty_ramp_iterations: 2000
