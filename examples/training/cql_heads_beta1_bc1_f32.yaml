# Session 14: cql_heads_beta1_f32.yaml with a cloning term ten times as strong (bc_weight 1,
# TD3+BC's normalization). There, each head flew 1.5-2 points below its sources alone while CQL's
# critics choosing between behaviour clones flew 94-95 %: heads nearer their data should let the
# critics' choice show in a policy CQL trained whole.
#   auvnav train-cql --dataset out/data/pid_noisy2_sac_explore2_dyn3000.h5 \
#       --config examples/training/cql_heads_beta1_bc1_f32.yaml --out DIR
# The dataset and the rest of the recipe: cql_heads_beta1_f32.yaml.
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 100}
seed: 1
total_updates: 80000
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
      reward_scale: 4, bc_weight: 1.0}
