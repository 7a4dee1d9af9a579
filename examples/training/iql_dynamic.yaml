# IQL (Kostrikov et al. 2022) on the dynamic scenes, the CQL runs' validation
# (cql_dynamic.yaml): the IQL paper's MuJoCo settings (expectile 0.7, temperature 3, learning
# rates 3e-4, tau 0.005) with rewards scaled as CORL's CQL (x20: returns of a few hundred, about
# the IQL paper's normalized range), decisions held 5 steps and the averaged policy as shipped.
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 100}
seed: 1
total_updates: 80000
eval_every: 5000
checkpoint_every: 5000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 3.0e-4, critic_lr: 3.0e-4, gamma: 0.99, tau: 0.005,
      batch: 256, action_repeat: 5, bfloat16: true, policy_average: 2.0e-4}
cql: {reward_scale: 20}
iql: {expectile: 0.7, temperature: 3, max_weight: 100}
