suite: /work/main/examples/suites/train_open.yaml
validation: {suite: /work/main/examples/suites/train_open.yaml, episodes: 50}
seed: 1
total_env_steps: 300000
parallel_envs: 16
start_steps: 10000
updates_per_step: 0.2
eval_every: 50000
checkpoint_every: 100000
threads: 1
sac: {action_repeat: 5}
