# Session 4, CQL on both sources flown over both task families (train.yaml and
# train_dynamic.yaml, 1500 tasks each; models/cql/README.md gives the dataset commands), chosen on
# validation_dynamic.yaml. bc_weight: models/cql's 0.1 and a weaker 0.03.
#   auvnav sweep examples/training/sweep_cql_mixed.yaml --out DIR
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/pid_sac_mixed3000.h5
seeds: [1]
variants:
  - name: mixed-bc0.1
    set: {}
  - name: mixed-bc0.03
    set: {cql.bc_weight: 0.03}
