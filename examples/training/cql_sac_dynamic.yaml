# The shipped CQL policy (models/cql): variant sacdyn-bc0.1-80k of sweep_cql_sac_long.yaml
# written out, so that `auvnav train-cql --dataset out/data/sac_dyn3000.h5 --config
# examples/training/cql_sac_dynamic.yaml` is that run alone. CQL(H) on decisions held 5 steps,
# beta 5, rewards x 4, 5k updates of cloning, then a cloning term kept in the actor's loss
# (bc_weight 0.1: not the paper's CQL, see docs/learning.md), the critics' passes in bfloat16
# (refused on a CPU without bfloat16 matrix instructions; set it to false there), validated on
# the dynamic scenes' family.
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 100}
seed: 1
total_updates: 80000
eval_every: 5000
checkpoint_every: 2500
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256, action_repeat: 5, bfloat16: true}
cql: {weight: 5, sampled_actions: 5, lagrange: false, backup_entropy: false, bc_steps: 5000,
      reward_scale: 4, bc_weight: 0.1}
