# The paper's training settings, as `csi-train --config` reads them:
#   csi-train --config data/train/paper.yaml --dataset D.npz --run_dir runs/x --iterations 15259
# These are csi-train's defaults, named so that a run can start from a copy (the command line wins).
# Whose is each value: [table] is the paper's hyper-parameter table (supplementary, TABLE II),
# [text] its experiment section, [ours] a value the paper does not give, chosen here (the
# comment says from where). A reader must not take [ours] for the paper's.
method: csi
num_envs: 4096              # [text] "4096 parallel simulated environments in Isaac Gym"
horizon: 32                 # [ours] rsl_rl / legged_gym's num_steps_per_env for AMP-style tasks
learning_rate: 5.0e-5       # [table] for all networks, fixed ("a fixed learning rate")
gamma: 0.95                 # [table] discount factor
lambda: 0.95                # [table] GAE
clip: 0.2                   # [table] PPO clip threshold
epochs: 5                   # [ours] rsl_rl's num_learning_epochs
minibatch_size: 32768       # [table] minibatch size
desired_kl: 0.0             # [table] a fixed rate (a commented-out line of the paper's source
                            #   speaks of an adaptive one at KL 0.015; not the published text)
entropy_coefficient: 0.0    # [ours] the paper names no entropy bonus
discriminator_batch: 512    # [table] discriminator batch size
discriminator_updates: 4    # [ours] discriminator minibatches per iteration (AMP_for_hardware takes 20: 5 epochs x 4, each a quarter of its rollout)
replay_size: 1000000        # [table] discriminator replay buffer size
w_style: 1.0                # [table] style-reward weight
w_joint_velocity: -1.0e-4   # [table] DoF velocity penalty weight
w_energy: -2.0e-5           # [table] energy penalty weight
w_action_rate: -1.0e-2      # [table] action-rate penalty weight
w_torque: -1.0e-4           # [table] torque penalty weight
max_episode_steps: 300      # [ours] episode time limit (6 s at 50 Hz)
checkpoint_every: 100       # [ours] bookkeeping
seed: 1                     # [ours] bookkeeping
# Fixed in code, not options, all [ours]: value-loss coefficient 1.0 and gradient clipping at
# norm 1.0 (lib/rl/ppo.h, rsl_rl's values), termination when the root drops below 0.4 x the
# robot's base height (lib/rl/env/env.h), policy, value and discriminator MLPs [512, 256] (AMP_for_hardware's;
# lib/rl/ppo.h, checkpoint.cpp), initial action std 0.3; CALM's networks follow its table. The discriminator's loss weights
# (imitation 1.0, condition-aware 1.0, weight decay 1e-4, gradient penalty 5.0) are [table]
# (lib/rl/losses.h), for every method but Baseline-II (CAMP too: "the same hyper-parameter
# settings as CSI"). The table's "Adjust Ratio 0.5" is unexplained in the text; our reading
# (csi-train --adjust_ratio, lib/rl/skill_sampling.h: skill draws weighted to the skills the
# discriminator scores lowest) is left out here because it is a guess and CALM, which shares
# this file in `make experiments`, has no labels to weight.
# [ours] the penalty ramp. With the paper's weights the energy and torque penalties cost about
# 0.13 a step against a style reward of about 0.01 in the first iterations, and standing still
# wins (the H1 learning check's probes); off for the first 1000 iterations (134M steps at
# 4096 x 32) and rising to full weight over the next 2000, the style reward shapes the motion
# first and the penalties hold for the remaining 80 % of the 15259 iterations. No skill-velocity
# warm start (w_skill_velocity 0): the paper's objective.
penalty_ramp_start: 1000
penalty_ramp_iterations: 2000
