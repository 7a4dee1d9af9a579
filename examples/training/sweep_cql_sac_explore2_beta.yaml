# Session 6: a weaker conservative penalty than beta 5 (the paper's, Table 2) on session 5's
# shipped setting (sweep_cql_sac_explore2_avg.yaml, dataset command there): with beta 5 the
# critics' Q(s, pi(s)) sits near -1100 while a flight's return is about +40 (rewards x 4), and
# letting them choose among the actor's draws made flights worse (docs/learning.md).
# Seed 2 (the shipped run's), one variant per rank:
#   mpirun -n 2 auvnav sweep examples/training/sweep_cql_sac_explore2_beta.yaml --out DIR
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_explore2_dyn3000.h5
seeds: [2]
variants:
  - name: sacexplore2-beta1-avg-80k
    set: {total_updates: 80000, eval_every: 5000, sac.policy_average: 2.0e-4, validation.episodes: 400, cql.weight: 1}
  - name: sacexplore2-beta0.25-avg-80k
    set: {total_updates: 80000, eval_every: 5000, sac.policy_average: 2.0e-4, validation.episodes: 400, cql.weight: 0.25}
