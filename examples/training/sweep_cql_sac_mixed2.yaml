# Session 4: the sac_mixed4500 run of sweep_cql_sac_mixed.yaml with a weaker cloning term, so
# that the critics weigh more in the actor's step (models/cql/README.md).
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_mixed4500.h5
seeds: [1]
variants:
  - name: sacmixed-bc0.03-40k
    set: {total_updates: 40000, eval_every: 5000, cql.bc_weight: 0.03}
