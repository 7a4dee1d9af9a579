# models/cql_heads' recipe over four seeds, one run per MPI rank, gathered in one table.
#   mpirun -n 2 auvnav sweep examples/training/sweep_cql_heads_seeds.yaml --out DIR
algorithm: cql
config: cql_heads.yaml
dataset: ../../out/data/pid_noisy2_sac_explore2_dyn3000.h5
seeds: [1, 2, 3, 4]
