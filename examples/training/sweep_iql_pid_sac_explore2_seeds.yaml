# Session 8: models/iql's setting (sweep_iql_pid_sac_explore2_long.yaml, temperature 10) with two
# more seeds, to see how much of `select`'s figure is the one run's critics. One run per rank:
#   mpirun -n 2 auvnav sweep examples/training/sweep_iql_pid_sac_explore2_seeds.yaml --out DIR
algorithm: cql
config: iql_dynamic.yaml
dataset: ../../out/data/pid_sac_explore2_dyn3000.h5
seeds: [2, 3]
variants:
  - name: pidsac-iql-e0.7-t10-300k
    set: {total_updates: 300000, eval_every: 10000, checkpoint_every: 10000, iql.temperature: 10}
