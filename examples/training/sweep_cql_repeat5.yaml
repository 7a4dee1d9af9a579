# Session 3's CQL sweep on decisions held 5 steps (cql_repeat5.yaml). Grouping five steps made the
# decision rewards five times larger, so beta 5 weighs five times less against the Bellman error
# than in session 2's runs: reward_scale 4 restores the balance of cql.yaml (20 x 0.02 a step).
# The second variant takes CORL's learning rates (actor 3e-5, critics 3e-4) against the drift
# of the policy after the cloning phase. The dataset: models/cql/README.md, "The dataset".
#   mpirun -n 2 auvnav sweep examples/training/sweep_cql_repeat5.yaml --out DIR
algorithm: cql
config: cql_repeat5.yaml
dataset: ../../out/data/pid_sac_1500.h5
seeds: [1]
variants:
  - {name: scale4, set: {cql.reward_scale: 4, total_updates: 30000}}
  - name: scale4-corl-lr
    set: {cql.reward_scale: 4, sac.actor_lr: 3.0e-5, sac.critic_lr: 3.0e-4, total_updates: 30000}
