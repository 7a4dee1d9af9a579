suite: /work/main/examples/suites/train_open.yaml
validation: {suite: /work/main/examples/suites/validation.yaml, episodes: 50}
seed: 1
total_env_steps: 150000
parallel_envs: 16
start_steps: 10000
updates_per_step: 0.5
eval_every: 25000
checkpoint_every: 50000
threads: 1
