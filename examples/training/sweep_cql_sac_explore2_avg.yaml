# Session 5: sweep_cql_sac_explore_avg.yaml on more exploring flights: sac's greedy flights and
# two exploring ones (generator seeds 0 and 1) over the same 3000 tasks of train_dynamic.yaml:
#   auvnav collect --suite examples/suites/train_dynamic.yaml \
#       --controllers sac,sac:explore=true,sac:explore=true:seed=1 --episodes 3000 --threads 2 \
#       --out out/data/sac_explore2_dyn3000.h5
# Seeds 1 and 2, one per rank:
#   mpirun -n 2 auvnav sweep examples/training/sweep_cql_sac_explore2_avg.yaml --out DIR
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_explore2_dyn3000.h5
seeds: [1, 2]
variants:
  - name: sacexplore2-bc0.1-avg-80k
    set: {total_updates: 80000, eval_every: 5000, sac.policy_average: 2.0e-4}
