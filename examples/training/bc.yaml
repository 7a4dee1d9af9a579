# Behaviour cloning, the offline baseline (models/offline_select's two clones: pid_noisy2_dyn3000.h5 and sac_explore2_noisy2_dyn3000.h5).
#   auvnav train-bc --dataset out/data/pid_noisy2_dyn3000.h5 --config examples/training/bc.yaml --out DIR
algorithm: bc
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 100}
seed: 1
total_updates: 100000
eval_every: 10000
checkpoint_every: 10000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 3.0e-4, batch: 256, action_repeat: 5, bfloat16: true,
      policy_average: 2.0e-4}
