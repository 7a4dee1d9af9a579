# models/cql_heads (and, with --seed 2, models/cql_heads_seed2): the paper's CQL with an actor of two heads.
#   auvnav train-cql --dataset out/data/pid_noisy2_sac_explore2_dyn3000.h5 --config examples/training/cql_heads.yaml --out DIR
algorithm: cql
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 100}
seed: 1
total_updates: 110000
eval_every: 5000
checkpoint_every: 2500
threads: 1
heads:
  - [pid_apf, "pid_apf:action_noise=0.3:noise_hold=5", "pid_apf:action_noise=0.6:noise_hold=5:noise_seed=1"]
  - [sac, "sac:explore=true", "sac:explore=true:seed=1"]
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256, action_repeat: 5, bfloat16: false,
      policy_average: 2.0e-4}
cql: {weight: 1, sampled_actions: 5, lagrange: false, backup_entropy: false, bc_steps: 5000,
      bc_weight: 0.1}
dataset: {reward_scale: 4}
lr_schedule: {kind: steps, at: [100000], actor_lr: [2.0e-5], critic_lr: [2.0e-5]}
