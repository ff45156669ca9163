# The humanoid locomotion check (make learning-check-humanoid): data/skills/check_humanoid.yaml on
# BRUCE, 256 x 32 x 4000 = 32.8M env steps. Tags: [table] the paper's table, [text] its text,
# [ours] with the reason; docs/notebook/2026-12-24-config-histories.md has how each was found.
num_envs: 256                  # [ours] this machine's budget (the paper: 4096)
horizon: 32                    # [table]
iterations: 4000               # [ours] 32.8M steps; the stride comes at 2400, the speed by 3600
minibatch_size: 1024           # [ours] the small budget's batch
learning_rate: 2.0e-4          # [ours] 4x the table's 5e-5, for a budget 60x smaller
desired_kl: 0.01               # [ours] rsl_rl's adaptive rate: the fixed rate fell apart from 15M steps
desired_kl_start: 1200         # [ours] a biped learns its skills only with the larger fixed step
entropy_coefficient: 0.01      # [ours] rsl_rl's: without it the action noise collapsed by 10M steps
gamma: 0.99                    # [ours] the table's 0.95 makes a fall cost only 0.4 s of reward
discriminator_updates: 1       # [ours] one step of 512 per iteration (the lineage takes 20-48)
discriminator_states: 25       # [ours] 0.5 s windows: one transition cannot show a gait (ASE: 10)
replay_size: 200000            # [ours] ASE's replay of windows
w_style: 1.0                   # [table]
w_joint_velocity: -1.0e-4      # [table]
w_energy: -2.0e-5              # [table]
w_action_rate: -1.0e-2         # [table]
w_torque: -1.0e-4              # [table]
penalty_ramp_start: 600        # [ours] the penalties' early cost made standing still optimal
penalty_ramp_iterations: 600   # [ours]
w_skill_velocity: 0.5          # [ours] the skill-velocity prior (issue "CSI itself carries the locomotion")
skill_velocity_kernel: laplace # [ours] a slope up to the target: Run reached its speed
skill_velocity_fade_start: 1200      # [ours] the run strides only once the weight is near 0
skill_velocity_fade_iterations: 1200 # [ours]
skill_velocity_floor: 0.4      # [ours] some weight back for Run's speed and the heading
skill_velocity_floor_start: 2400     # [ours]
checkpoint_every: 100          # [ours]
eval_trajectories: 120         # [ours] twice the check's rollouts: a steadier choice of checkpoint_best
eval_steps: 200                # [ours] the check's own length
threads: 1                     # [ours] two runs side by side at one thread each beat one at two
seed: 72                       # [ours] the first of data/train/check_seeds.yaml's fresh seeds
