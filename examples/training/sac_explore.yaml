# A variant of sac.yaml kept for the record of what was tried: the paper's target entropy of -3
# let the temperature collapse within 100k steps and the policy settled into circling with the
# rudder held at its limit (where further increments change nothing, so nothing explores out of
# it). This run keeps more entropy (-1) and starts hotter.
suite: ../suites/train.yaml
validation: {suite: ../suites/validation.yaml, episodes: 50}
seed: 2
total_env_steps: 800000
parallel_envs: 16
start_steps: 20000
updates_per_step: 0.5
eval_every: 25000
checkpoint_every: 25000
replay_capacity: 1000000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -1, initial_alpha: 0.2, batch: 256}
