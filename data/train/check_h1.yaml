# The learning check's training settings (make learning-check, make demo), for
# data/skills/check_h1.yaml on data/robots/h1/h1_fixed.yaml: 128 environments x 32 steps,
# 400 iterations (given by the Makefile) = 1.6M steps, about 6 minutes on 2 idle cores.
# Against the paper's table: a 4x learning rate, one discriminator step per iteration and
# the four regularisers off, because with the paper's weights the energy and torque penalties
# outweigh the style reward this early and standing still wins.
num_envs: 128
horizon: 32
minibatch_size: 1024
learning_rate: 2.0e-4
discriminator_updates: 1
w_energy: 0
w_torque: 0
w_joint_velocity: 0
w_action_rate: 0
checkpoint_every: 50
threads: 2
seed: 1
