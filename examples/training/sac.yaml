# The shipped SAC policy. The paper's Table 2 (4 x 128, lr 1e-4, gamma 0.99, tau 0.01, target
# entropy -3, batch 256) on examples/suites/train.yaml, with three additions that session 2's
# runs showed SAC needs here (docs/learning.md, docs/experiments/sac-session2): each decision
# held for 5 steps (action_repeat), the progress reward (k_progress, on by default), and a
# curriculum that starts in open water.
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
