# Session 6: CQL's Lagrange variant (the penalty's weight learned so that the gap between the
# log-sum-exp and the data's Q stays near target_gap) on session 5's shipped setting
# (sweep_cql_sac_explore2_avg.yaml, dataset command there). Fixed beta 5 kept the gap near 5
# and the values far below the returns; beta 0.25 near 3 (docs/experiments/cql-session6).
# Seed 2, one variant per rank:
#   mpirun -n 2 auvnav sweep examples/training/sweep_cql_sac_explore2_lagrange.yaml --out DIR
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_explore2_dyn3000.h5
seeds: [2]
variants:
  - name: sacexplore2-lagrange1-avg-80k
    set: {total_updates: 80000, eval_every: 5000, sac.policy_average: 2.0e-4, validation.episodes: 400, cql.lagrange: true, cql.target_gap: 1}
  - name: sacexplore2-lagrange3-avg-80k
    set: {total_updates: 80000, eval_every: 5000, sac.policy_average: 2.0e-4, validation.episodes: 400, cql.lagrange: true, cql.target_gap: 3}
