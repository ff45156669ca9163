# The humanoid check with the style reward carrying the skills (issue "CSI itself carries the
# locomotion"), a candidate: check_humanoid.yaml's PPO with the discriminator trained as the
# method's lineage trains it (check_aliengo_style.yaml's levers, BRUCE's 0.5 s windows) and the
# skill-velocity prior constant at a quarter of the style weight (no fade, no floor),
# 256 x 32 x 6104 = 50.0M env steps (the issue's budget). Tuned on seed 71 only.
# Tags: [table] the paper's table, [lineage] ASE / AMP_for_hardware, [ours] with the reason.
num_envs: 256                  # [ours] this machine's budget (the paper: 4096)
horizon: 32                    # [table]
iterations: 6104               # [ours] 50M env steps, the issue's budget for a fresh seed
minibatch_size: 1024           # [ours] the small budget's batch
learning_rate: 2.0e-4          # [ours] 4x the table's 5e-5, for a budget 60x smaller
desired_kl: 0.01               # [ours] rsl_rl's adaptive rate
desired_kl_start: 1200         # [ours] a biped learns its skills only with the larger fixed step
entropy_coefficient: 0.01      # [ours] rsl_rl's: without it the action noise collapsed by 10M steps
gamma: 0.99                    # [ours] the table's 0.95 makes a fall cost only 0.4 s of reward
discriminator_updates: 8       # [lineage] several steps an iteration (ASE 48, AMP_for_hardware 20)
discriminator_batch: 1024      # [lineage]
discriminator_states: 25       # [ours] 0.5 s windows: a biped's stride (AlienGo's gaits: 10)
discriminator_history: reference  # [lineage] ASE: a reference start's window holds its clip's frames
replay_size: 200000            # [ours] ASE's replay of windows
w_style: 1.0                   # [table]
w_joint_velocity: -1.0e-4      # [table]
w_energy: -2.0e-5              # [table]
w_action_rate: -1.0e-2         # [table]
w_torque: -1.0e-4              # [table]
penalty_ramp_start: 600        # [ours] the penalties' early cost made standing still optimal
penalty_ramp_iterations: 600   # [ours] full weight from iteration 1200
w_skill_velocity: 0.25         # [ours] constant, a quarter of w_style: the bound the issue sets
skill_velocity_kernel: laplace # [ours] a slope up to the target
checkpoint_every: 100          # [ours]
eval_trajectories: 120         # [ours] twice the check's rollouts: a steadier choice of checkpoint_best
eval_steps: 200                # [ours] the check's own length
threads: 1                     # [ours] two runs side by side at one thread each beat one at two
seed: 71                       # [ours] the humanoid's tuning seed (check_seeds.yaml: no check counts it)
