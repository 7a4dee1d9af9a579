# Session 9: models/iql's run (pidsac-iql-e0.7-t10-300k-seed1 of
# sweep_iql_pid_sac_explore2_long.yaml) resumed at 300k updates with the actor drawn by max Q
# (SAC's actor with a cloning term, docs/learning.md) instead of weighted cloning:
#   mkdir -p DIR/checkpoints && cp -r RUN/train/checkpoints/update-300000 DIR/checkpoints/ &&
#   echo update-300000 > DIR/checkpoints/latest
#   auvnav train-cql --resume --out DIR --config examples/training/iql_maxq_resume.yaml \
#       --dataset out/data/pid_sac_explore2_dyn3000.h5
# Session 9 ran bc_weight 0.01, 0.03, 0.05 (this file), 0.1 and 0.3.
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 400}
seed: 1
total_updates: 340000
eval_every: 5000
checkpoint_every: 5000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 3.0e-4, critic_lr: 3.0e-4, gamma: 0.99, tau: 0.005, batch: 256, action_repeat: 5, bfloat16: true, policy_average: 2.0e-4}
cql: {reward_scale: 20}
iql: {expectile: 0.7, temperature: 10, max_weight: 100, extraction: max_q, bc_weight: 0.05}
