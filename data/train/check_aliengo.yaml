# The AlienGo locomotion check's training settings (make learning-check-aliengo), for
# data/skills/check_aliengo.yaml: 256 environments x 32 steps x 1600 iterations = 13.1M env
# steps, about 50 minutes on 2 idle cores. docs/learning.md has the curves and what was tried.
# Against the paper's table (data/train/paper.yaml):
#   - a 4x learning rate, minibatches of 1024, one discriminator step per iteration (as the
#     H1 learning check), for a budget 150x smaller than the paper's 2e9 steps;
#   - the adaptive learning rate (desired_kl 0.01, rsl_rl's schedule, as AMP_for_hardware trains
#     these very motions). With the fixed 2e-4, 32 % of the check's rollouts fell (seed 3):
#     starts in the canter that could not brake into another gait, and the canter itself; with
#     the schedule the same seed fell in 1.7 % (accuracy 0.98; docs/learning.md);
#   - the skill-velocity reward (ours) at weight 0.5 throughout. With style alone the robot
#     stood still at 1.2M steps (accuracy 0.17). Faded out (full to iteration 500, 0 by 900,
#     seed 2) the skills stayed recognisable (accuracy 1.00 at 850) but slowed below their
#     references under the penalties: pace 0.50 m/s against 1.01, canter 1.98 against 3.21;
#   - the paper's four penalty weights, ramped in from iteration 300 over 300 iterations;
#   - 1600 iterations: at 1200 (seed 3) Trot Backward was still 0.35 m/s slower than its reference.
# Tuned on seeds 1-4 (docs/learning.md); seed 5 showed the oscillation that the evaluated
# checkpoint_best.pt answers. The in-training evaluation runs the check's own protocol (60 x 200,
# its rollout seed 7 against the check's 1): at 30 x 150 it missed seed 6's mid-turn falls, and
# seed 6 failed by one fall (3 of 60) once the observation gained the yaw rate. The check runs
# seed 7, which no tuning saw (it passes: accuracy 1.00, no falls in 60, every gait at its rates).
# Three PPO epochs instead of rsl_rl's five (--epochs 3) passed on fresh seed 8 as well (1 of 60
# falling) with an iteration 23 % shorter; one seed, so five stay (docs/learning.md, Throughput).
num_envs: 256
horizon: 32
iterations: 1600
minibatch_size: 1024
learning_rate: 2.0e-4
desired_kl: 0.01
discriminator_updates: 1
w_style: 1.0
w_joint_velocity: -1.0e-4
w_energy: -2.0e-5
w_action_rate: -1.0e-2
w_torque: -1.0e-4
penalty_ramp_start: 300
penalty_ramp_iterations: 300
w_skill_velocity: 0.5
checkpoint_every: 50
eval_trajectories: 60
eval_steps: 200
threads: 2
seed: 7
