# Session 12: CQL with a switching actor of two heads, one learning from pid_apf's flights (clean
# and noisy), one from sac's (greedy and exploring); the policy flies, each decision, the head the
# critics value most, and the backup and the CQL term take the same choice (`heads` in
# docs/learning.md). Otherwise models/cql's recipe, with a weaker penalty (beta 1, not 5): with
# beta 5 the critics chose pid_apf's head where sac's head alone flew better (cql_heads_b.yaml).
#   auvnav collect --suite examples/suites/train_dynamic.yaml --controllers pid_apf,\
#       pid_apf:action_noise=0.3:noise_hold=5,pid_apf:action_noise=0.6:noise_hold=5:noise_seed=1,\
#       sac,sac:explore=true,sac:explore=true:seed=1 --episodes 3000 --threads 2 \
#       --out out/data/pid_noisy2_sac_explore2_dyn3000.h5
#   auvnav train-cql --dataset out/data/pid_noisy2_sac_explore2_dyn3000.h5 \
#       --config examples/training/cql_heads_100k.yaml --out DIR
# Flown as select:model=DIR/policy (its select.json names the heads). Session 13: cql_heads_beta1.yaml
# in float32, for CPUs without bfloat16 matrix instructions (AMD EPYC, AVX2 only; one thread:
# two took 2.3x longer an update there). models/cql_heads, first stage: cql_heads_beta1_f32_120k.yaml's
# run stopped at 100000 updates (nothing but the loop's end depends on total_updates); then
# --resume the same DIR with cql_heads_anneal_110k.yaml (models/cql_heads/README.md).
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 100}
seed: 1
total_updates: 100000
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
      reward_scale: 4, bc_weight: 0.1}
