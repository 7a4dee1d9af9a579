# Session 11: models/iql's setting (variant pidsac-iql-e0.7-t10-300k of
# sweep_iql_pid_sac_explore2_long.yaml) on pid_apf's flights clean and with exploration noise
# beside sac's greedy and exploring ones (the dataset command is in cql_mix_noisy.yaml):
#   auvnav train-cql --dataset out/data/pid_noisy2_sac_explore2_dyn3000.h5 \
#       --config examples/training/iql_mix_noisy.yaml --out DIR
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 100}
seed: 1
total_updates: 300000
eval_every: 10000
checkpoint_every: 10000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 3.0e-4, critic_lr: 3.0e-4, gamma: 0.99, tau: 0.005,
      batch: 256, action_repeat: 5, bfloat16: true, policy_average: 2.0e-4}
cql: {reward_scale: 20}
iql: {expectile: 0.7, temperature: 10, max_weight: 100}
