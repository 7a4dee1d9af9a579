# Session 3's second CQL sweep. The first (sweep_cql_repeat5.yaml) showed the policy leaving the
# logged actions as soon as cloning stopped: 82 % validation after 5k updates of cloning, 4-40 %
# after. Here the actor keeps a cloning term after the warm start (cql.bc_weight, relative to
# |Q|, TD3+BC's normalization), and the bfloat16 critic passes are measured against float32 on
# the same run. The dataset: models/cql/README.md, "The dataset".
#   mpirun -n 2 auvnav sweep examples/training/sweep_cql_bc.yaml --out DIR
algorithm: cql
config: cql_repeat5.yaml
dataset: ../../out/data/pid_sac_1500.h5
seeds: [1]
variants:
  - name: bc0.1-bf16
    set: {cql.reward_scale: 4, cql.bc_weight: 0.1, sac.bfloat16: true, total_updates: 30000}
  - name: bc0.1-fp32
    set: {cql.reward_scale: 4, cql.bc_weight: 0.1, total_updates: 30000}
  - name: bc0.5-bf16
    set: {cql.reward_scale: 4, cql.bc_weight: 0.5, sac.bfloat16: true, total_updates: 30000}
