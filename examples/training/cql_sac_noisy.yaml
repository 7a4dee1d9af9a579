# Session 11: models/cql's recipe and seed (cql_sac_dynamic.yaml, weight average, seed 2) on
# its dataset plus sac's flights with exploration noise on its increments (action_noise 0.3
# and 0.6, each draw held for a decision of 5 steps):
#   auvnav collect --suite examples/suites/train_dynamic.yaml --controllers sac,sac:explore=true,\
#       sac:explore=true:seed=1,sac:action_noise=0.3:noise_hold=5,\
#       sac:action_noise=0.6:noise_hold=5:noise_seed=1 --episodes 3000 --threads 2 \
#       --out out/data/sac_explore2_noisy2_dyn3000.h5
#   auvnav train-cql --dataset out/data/sac_explore2_noisy2_dyn3000.h5 \
#       --config examples/training/cql_sac_noisy.yaml --out DIR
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
      reward_scale: 4, bc_weight: 0.1}
