# A few seconds of SAC, for tests that need a real actor folder.
suite: ../../examples/suites/train.yaml
validation: {suite: ../../examples/suites/validation.yaml, episodes: 2}
seed: 3
total_env_steps: 1200
parallel_envs: 4
start_steps: 400
updates_per_step: 0.25
eval_every: 1200
checkpoint_every: 1200
sac: {hidden: 16, layers: 2, batch: 32, action_repeat: 2}
