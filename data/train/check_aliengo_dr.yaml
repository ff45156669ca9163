# The AlienGo check trained with domain randomisation (issue "Beyond one simulator"): the
# style-carried recipe of check_aliengo_style.yaml with legged_gym's and AMP_for_hardware's
# randomisations, for the sim-to-sim table (make sim2sim-aliengo on its run).
# Tags: [table] the paper's table, [lineage] ASE / AMP_for_hardware, [legged_gym] its defaults,
# [ours] with the reason.
num_envs: 256                  # [ours] this machine's budget (the paper: 4096)
horizon: 32                    # [table]
iterations: 2441               # [ours] 20M env steps, the plain recipe's budget
minibatch_size: 1024           # [ours] the small budget's batch
learning_rate: 2.0e-4          # [ours] 4x the table's 5e-5, for a budget 150x smaller
desired_kl: 0.01               # [ours] rsl_rl's adaptive rate
gamma: 0.97                    # [ours] 0.67 s ahead: 0.95 fell more (seeds 62, 63), 0.99 slowed the turns (61)
discriminator_updates: 8       # [lineage]
discriminator_batch: 1024      # [lineage]
discriminator_states: 10       # [ours] 10-state windows: the gaits' cadence
discriminator_history: reference  # [lineage] ASE
replay_size: 200000            # [ours] windows of 10 states
w_style: 1.0                   # [table]
w_joint_velocity: -1.0e-4      # [table]
w_energy: -2.0e-5              # [table]
w_action_rate: -1.0e-2         # [table]
w_torque: -1.0e-4              # [table]
penalty_ramp_start: 300        # [ours]
penalty_ramp_iterations: 300   # [ours]
w_skill_velocity: 0.25         # [ours] a quarter of w_style, as check_aliengo_style.yaml
dr_friction: [0.5, 1.25]       # [legged_gym] friction_range
dr_gain_scale: [0.9, 1.1]      # [ours] +-10 % on kp and kd (human2humanoid randomises gains by +-25 %)
dr_motor_strength: [0.9, 1.1]  # [legged_gym] (rsl's motor strength range)
dr_mass_scale: [0.9, 1.1]      # [ours] every link +-10 % (legged_gym adds -1..1 kg to the base: +-5 % of AlienGo's 20 kg)
dr_com_offset: 0.03            # [ours] the root's centre of mass within +-3 cm per axis
dr_max_delay_steps: 1          # [ours] up to one 20 ms control step, human2humanoid's 0-20 ms
dr_push_interval_s: 5          # [ours] legged_gym's 15 s, more often for our 6 s episodes
dr_push_velocity: 1.0          # [legged_gym] max_push_vel_xy
dr_observation_noise: [root_linear_velocity=0.1, root_angular_velocity=0.2, projected_gravity=0.05, joint_positions=0.01, joint_velocities=1.5]  # [legged_gym] noise_scales
checkpoint_every: 50           # [ours]
eval_trajectories: 120         # [ours] twice the check's rollouts: a steadier choice of checkpoint_best
eval_steps: 200                # [ours]
threads: 2                     # [ours] one run alone on 2 cores (THREADS=1 beside another)
seed: 65                       # [ours] a fresh seed, none of check_seeds.yaml's, written before its run
