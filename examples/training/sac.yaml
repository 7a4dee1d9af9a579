# The shipped SAC policy: the paper's Table 2 (4 x 128, lr 1e-4, gamma 0.99, tau 0.01, target
# entropy -3, batch 256), on examples/suites/train.yaml.
suite: ../suites/train.yaml
validation: {suite: ../suites/validation.yaml, episodes: 50}
seed: 1
total_env_steps: 600000
parallel_envs: 16
start_steps: 10000
updates_per_step: 0.5
eval_every: 25000
checkpoint_every: 25000
replay_capacity: 1000000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256}
