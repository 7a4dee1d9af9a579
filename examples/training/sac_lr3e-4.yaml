# A variant of sac.yaml kept for the record of what was tried: the paper's learning rate 1e-4 with
# rewards scaled by 0.01 learned nothing in 375k steps (the dense LOS term, a few thousandths a
# step, was below the temperature's entropy bonus). This run uses the common SAC rate 3e-4, a
# reward scale of 0.1 and one update per environment step.
suite: ../suites/train.yaml
validation: {suite: ../suites/validation.yaml, episodes: 50}
seed: 3
total_env_steps: 400000
parallel_envs: 16
start_steps: 10000
updates_per_step: 1.0
eval_every: 25000
checkpoint_every: 25000
replay_capacity: 1000000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 3.0e-4, critic_lr: 3.0e-4, alpha_lr: 3.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256}
reward: {scale: 0.1}
