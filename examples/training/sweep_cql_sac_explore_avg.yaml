# Session 5: sweep_cql_sac_explore.yaml's run with the shipped policy a moving average of the
# actor (sac.policy_average 2e-4: about the last 5000 updates). Without it, that run's
# validation swung between 90 and 95 % from one evaluation to the next. Seeds 1 and 2, one per
# rank:
#   mpirun -n 2 auvnav sweep examples/training/sweep_cql_sac_explore_avg.yaml --out DIR
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_explore_dyn3000.h5
seeds: [1, 2]
variants:
  - name: sacexplore-bc0.1-avg-80k
    set: {total_updates: 80000, eval_every: 5000, sac.policy_average: 2.0e-4}
