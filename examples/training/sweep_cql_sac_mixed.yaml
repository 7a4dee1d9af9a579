# Session 4: CQL on sac's flights of both task families (train.yaml 1500 tasks, train_dynamic.yaml
# 3000 tasks: sac_mixed4500, models/cql/README.md), chosen on validation_dynamic.yaml.
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_mixed4500.h5
seeds: [1]
variants:
  - name: sacmixed-bc0.1-60k
    set: {total_updates: 60000, eval_every: 5000}
