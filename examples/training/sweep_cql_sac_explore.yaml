# Session 5: the shipped run's setting (sweep_cql_sac_long.yaml) on flights with more than one
# action per situation: sac's greedy flights and its exploring ones (actions drawn from its own
# Gaussian) over the same 3000 tasks of train_dynamic.yaml:
#   auvnav collect --suite examples/suites/train_dynamic.yaml --controllers sac,sac:explore=true \
#       --episodes 3000 --threads 2 --out out/data/sac_explore_dyn3000.h5
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_explore_dyn3000.h5
seeds: [1]
variants:
  - name: sacexplore-bc0.1-80k
    set: {total_updates: 80000, eval_every: 5000}
