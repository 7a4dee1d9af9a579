# models/cql: the paper's CQL with its single Gaussian actor, from sac's greedy and exploring flights.
#   auvnav train-cql --dataset out/data/sac_explore2_dyn3000.h5 --config examples/training/cql.yaml --out DIR
algorithm: cql
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 100}
seed: 2
total_updates: 80000
eval_every: 5000
checkpoint_every: 2500
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256, action_repeat: 5, bfloat16: true,
      policy_average: 2.0e-4}
cql: {weight: 5, sampled_actions: 5, lagrange: false, backup_entropy: false, bc_steps: 5000,
      bc_weight: 0.1}
dataset: {reward_scale: 4}
