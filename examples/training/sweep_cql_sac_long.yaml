# Session 4: CQL on sac's flights of the dynamic family (sac_dyn3000, models/cql/README.md) run
# longer: sweep_cql_sac_dyn.yaml's run was still rising at 30k updates (84 -> 89 % on
# validation_dynamic from 20k to 27.5k).
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_dyn3000.h5
seeds: [1]
variants:
  - name: sacdyn-bc0.1-80k
    set: {total_updates: 80000, eval_every: 5000}
