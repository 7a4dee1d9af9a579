# The shipped CQL policy (models/cql): variant bc0.1-bf16 of sweep_cql_bc.yaml written out, so
# that `auvnav train-cql --config examples/training/cql_bc.yaml` is that run alone (the same
# training curves, checked). CQL(H) on decisions held 5 steps, beta 5, rewards x 4, 5k updates
# of cloning, then a cloning term kept in the actor's loss (bc_weight 0.1: not the paper's CQL,
# see docs/learning.md), the critics' passes in bfloat16 (refused on a CPU without bfloat16
# matrix instructions; set it to false there: the float32 run of the same seed reached 82 %
# validation where this one reached 84 %).
validation: {suite: ../suites/validation.yaml, episodes: 50}
seed: 1
total_updates: 30000
eval_every: 2500
checkpoint_every: 2500
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256, action_repeat: 5, bfloat16: true}
cql: {weight: 5, sampled_actions: 5, lagrange: false, backup_entropy: false, bc_steps: 5000,
      reward_scale: 4, bc_weight: 0.1}
