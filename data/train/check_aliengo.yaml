# The AlienGo locomotion check (make learning-check-aliengo): data/skills/check_aliengo.yaml,
# 256 x 32 x 1600 = 13.1M env steps. Tags: [table] the paper's table, [ours] with the reason;
# docs/notebook/2026-12-24-config-histories.md has how each was found.
num_envs: 256                  # [ours] this machine's budget (the paper: 4096)
horizon: 32                    # [table]
iterations: 1600               # [ours] at 1200 Trot Backward was still 0.35 m/s slow
minibatch_size: 1024           # [ours] the small budget's batch
learning_rate: 2.0e-4          # [ours] 4x the table's 5e-5, for a budget 150x smaller
desired_kl: 0.01               # [ours] rsl_rl's adaptive rate: with the fixed one 32 % of rollouts fell
discriminator_updates: 1       # [ours] one step of 512 per iteration (the lineage takes 20-48)
w_style: 1.0                   # [table]
w_joint_velocity: -1.0e-4      # [table]
w_energy: -2.0e-5              # [table]
w_action_rate: -1.0e-2         # [table]
w_torque: -1.0e-4              # [table]
penalty_ramp_start: 300        # [ours] the penalties' early cost made standing still optimal
penalty_ramp_iterations: 300   # [ours]
w_skill_velocity: 0.5          # [ours] the skill-velocity prior (issue "CSI itself carries the locomotion")
checkpoint_every: 50           # [ours]
eval_trajectories: 60          # [ours] the check's own protocol, on another rollout seed
eval_steps: 200                # [ours]
threads: 2                     # [ours] one run alone on 2 cores (THREADS=1 beside another)
seed: 7                        # [ours] a seed no tuning saw, fixed before its run
