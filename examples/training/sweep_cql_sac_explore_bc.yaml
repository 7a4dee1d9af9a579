# Session 5: sweep_cql_sac_explore.yaml's run with a weaker cloning term (bc_weight 0.1 -> 0.03):
# with exploring flights in the data the critics see other actions than sac's greedy one, so
# the actor may be let further from the data.
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_explore_dyn3000.h5
seeds: [1]
variants:
  - name: sacexplore-bc0.03-80k
    set: {total_updates: 80000, eval_every: 5000, cql.bc_weight: 0.03}
