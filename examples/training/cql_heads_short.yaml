# cql_heads.yaml in 20k updates at 3x the rates, with a cosine decay: a recipe to try changes on in an hour.
#   auvnav train-cql --dataset out/data/pid_noisy2_sac_explore2_dyn3000.h5 --config examples/training/cql_heads_short.yaml --out DIR
base: cql_heads.yaml
total_updates: 20000
eval_every: 2500
sac: {actor_lr: 3.0e-4, critic_lr: 3.0e-4}
cql: {bc_steps: 2000}
lr_schedule: {kind: cosine, final_factor: 0.1}
