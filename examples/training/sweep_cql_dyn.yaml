# Session 4, CQL on the dynamic task family only (train_dynamic.yaml, 1500 tasks flown by
# pid_apf and sac), chosen on validation_dynamic.yaml (models/cql/README.md).
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/pid_sac_dyn1500.h5
seeds: [1]
variants:
  - name: dyn-bc0.1
    set: {}
