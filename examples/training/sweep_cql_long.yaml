# Does CQL with the cloning term keep improving with far more updates? models/cql's settings
# (cql_bc.yaml) for 100k updates instead of 30k (the paper ran about 770k). Started at the end of
# session 3 for the next one to read.
#   auvnav sweep examples/training/sweep_cql_long.yaml --out DIR
algorithm: cql
config: cql_bc.yaml
dataset: ../../out/data/pid_sac_1500.h5
seeds: [1]
variants:
  - {name: bc0.1-bf16-100k, set: {total_updates: 100000, eval_every: 5000, checkpoint_every: 5000}}
