# models/sac_sonar: SAC online over every world family, seeing the sonar (auvnav-sonar).
#   auvnav train-sac examples/training/sac_sonar.yaml --out DIR
# Open water first, then train_worlds.yaml (a mix of every shipped family, new tasks); the vehicle
# sees the sonar fan and the tracked moving obstacles; decisions held 5 steps as in sac.yaml.
observation: auvnav-sonar
suite: ../suites/train_worlds.yaml
curriculum:
  - {suite: ../suites/train_open.yaml, episodes: 800}
validation: {suite: ../suites/validation_worlds.yaml, episodes: 45}
seed: 1
total_env_steps: 1000000
parallel_envs: 16
start_steps: 10000
warmup_hold: 20
updates_per_step: 0.4
eval_every: 150000
checkpoint_every: 100000
replay_capacity: 1000000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256, action_repeat: 5}
