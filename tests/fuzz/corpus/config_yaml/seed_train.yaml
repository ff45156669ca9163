num_envs: 64
learning_rate: 2.0e-4
method: csi
label: [Walk, Run]
standardize: true
seed: 7
