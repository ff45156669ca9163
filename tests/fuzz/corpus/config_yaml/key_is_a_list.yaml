? [a, b]
: 3
num_envs: 4
