# The AlienGo check with the style reward carrying the gaits (issue "CSI itself carries the
# locomotion"): check_aliengo.yaml's recipe with the skill-velocity prior at a quarter of the
# style weight, the discriminator trained as the method's lineage trains it and seeing 10-state
# windows filled from the clips, 256 x 32 x 2441 = 20.0M env steps (the issue's budget).
# Tags: [table] the paper's table, [lineage] ASE / AMP_for_hardware, [ours] with the reason.
num_envs: 256                  # [ours] this machine's budget (the paper: 4096)
horizon: 32                    # [table]
iterations: 2441               # [ours] 20M env steps, the issue's budget for a fresh seed
minibatch_size: 1024           # [ours] the small budget's batch
learning_rate: 2.0e-4          # [ours] 4x the table's 5e-5, for a budget 150x smaller
desired_kl: 0.01               # [ours] rsl_rl's adaptive rate
gamma: 0.97                    # [ours] 0.67 s ahead: 0.95 fell more (seeds 62, 63), 0.99 slowed the turns (61)
discriminator_updates: 8       # [lineage] several steps an iteration (ASE 48, AMP_for_hardware 20)
discriminator_batch: 1024      # [lineage]
discriminator_states: 10       # [ours] 10-state windows: the gaits' cadence
discriminator_history: reference  # [lineage] ASE: a reference start's window holds its clip's frames
replay_size: 200000            # [ours] windows of 10 states
w_style: 1.0                   # [table]
w_joint_velocity: -1.0e-4      # [table]
w_energy: -2.0e-5              # [table]
w_action_rate: -1.0e-2         # [table]
w_torque: -1.0e-4              # [table]
penalty_ramp_start: 300        # [ours] the penalties' early cost made standing still optimal
penalty_ramp_iterations: 300   # [ours] full weight from iteration 600
w_skill_velocity: 0.25         # [ours] constant, a quarter of w_style: the bound the issue sets
checkpoint_every: 50           # [ours]
eval_trajectories: 120         # [ours] twice the check's rollouts: a steadier choice of checkpoint_best
eval_steps: 200                # [ours]
threads: 2                     # [ours] one run alone on 2 cores (THREADS=1 beside another)
seed: 67                       # [ours] the first of check_seeds.yaml's fresh seeds
