# Behaviour cloning of one source's flights (IQL at temperature 0: every advantage weight is 1,
# so the actor's loss is the logged actions' log-likelihood; the critics train beside it and are
# not used by the actor). Session 10: clones of pid_apf and of sac, to stand in for the sources
# in `select` (docs/experiments/iql-session10).
#   auvnav train-cql --dataset out/data/pid_dyn3000.h5 --config examples/training/bc_dynamic.yaml --out DIR
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 100}
seed: 1
total_updates: 100000
eval_every: 10000
checkpoint_every: 10000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 3.0e-4, critic_lr: 3.0e-4, gamma: 0.99, tau: 0.005,
      batch: 256, action_repeat: 5, bfloat16: true, policy_average: 2.0e-4}
cql: {reward_scale: 20}
iql: {expectile: 0.7, temperature: 0, max_weight: 100}
