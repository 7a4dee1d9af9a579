# models/sac: SAC online over train.yaml, the paper's Table 2 with decisions held 5 steps.
#   auvnav train-sac examples/training/sac.yaml --out DIR
suite: ../suites/train.yaml
curriculum:
  - {suite: ../suites/train_open.yaml, episodes: 800}
validation: {suite: ../suites/validation.yaml, episodes: 50}
seed: 1
total_env_steps: 1200000
parallel_envs: 16
start_steps: 10000
warmup_hold: 20
updates_per_step: 0.4
eval_every: 50000
checkpoint_every: 50000
replay_capacity: 1000000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256, action_repeat: 5}
