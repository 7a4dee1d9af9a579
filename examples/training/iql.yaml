# models/iql: IQL (advantage-weighted cloning) from pid_apf's, sac's and sac's exploring flights.
#   auvnav train-iql --dataset out/data/pid_sac_explore2_dyn3000.h5 --config examples/training/iql.yaml --out DIR
algorithm: iql
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 100}
seed: 1
total_updates: 300000
eval_every: 10000
checkpoint_every: 10000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 3.0e-4, critic_lr: 3.0e-4, gamma: 0.99, tau: 0.005,
      batch: 256, action_repeat: 5, bfloat16: true, policy_average: 2.0e-4}
iql: {expectile: 0.7, temperature: 10, max_weight: 100}
dataset: {reward_scale: 20}
