# Session 4: the seed spread of sweep_cql_sac_dyn.yaml's run (sac_dyn3000, 30k updates), seeds 2
# and 3, one per rank:
#   mpirun -n 2 auvnav sweep examples/training/sweep_cql_sac_seeds.yaml --out DIR
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_dyn3000.h5
seeds: [2, 3]
variants:
  - name: sacdyn-bc0.1
    set: {}
