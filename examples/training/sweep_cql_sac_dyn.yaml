# Session 4, CQL on one source: sac alone over 3000 tasks of the dynamic family
# (train_dynamic.yaml), chosen on validation_dynamic.yaml (models/cql/README.md).
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_dyn3000.h5
seeds: [1]
variants:
  - name: sacdyn-bc0.1
    set: {}
