# Session 10: iql_maxq_resume.yaml with the actor's cloning term on sac's rows only
# (clone_sources): the critics and value still learn from every row, pid_apf's included; the
# actor is drawn by max Q on them and held near sac's logged actions, not the average of sac's
# and pid_apf's. Resumed from models/iql's run at 300k as iql_maxq_resume.yaml says:
#   mkdir -p DIR/checkpoints && cp -r RUN/train/checkpoints/update-300000 DIR/checkpoints/ &&
#   echo update-300000 > DIR/checkpoints/latest
#   auvnav train-cql --resume --out DIR --config examples/training/iql_maxq_sac_anchor.yaml \
#       --dataset out/data/pid_sac_explore2_dyn3000.h5
# Session 10 ran bc_weight 0.05, 0.1 (this file), 0.2 and 0.4 (docs/experiments/iql-session10).
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 400}
seed: 1
total_updates: 340000
eval_every: 5000
checkpoint_every: 5000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 3.0e-4, critic_lr: 3.0e-4, gamma: 0.99, tau: 0.005, batch: 256, action_repeat: 5, bfloat16: true, policy_average: 2.0e-4}
cql: {reward_scale: 20}
iql: {expectile: 0.7, temperature: 10, max_weight: 100, extraction: max_q, bc_weight: 0.1}
clone_sources: [sac, "sac:explore=true", "sac:explore=true:seed=1"]
