# Session 3's third CQL sweep. With a cloning term (sweep_cql_bc.yaml, bc_weight 0.1) the policy no
# longer collapses (80-84 % validation over 30k updates, 70 % on dynamic100) but collides more
# than either source (28 %): a Gaussian actor cloning two controllers at once flies between
# them. Here: a stronger penalty on actions the data never took (beta 20), or a weaker pull to
# the data (bc_weight 0.02) that leaves the critics to pick one controller's choice.
#   mpirun -n 2 auvnav sweep examples/training/sweep_cql_bc2.yaml --out DIR
algorithm: cql
config: cql_repeat5.yaml
dataset: ../../out/data/pid_sac_1500.h5
seeds: [1]
variants:
  - name: beta20-bc0.1-bf16
    set: {cql.weight: 20, cql.reward_scale: 4, cql.bc_weight: 0.1, sac.bfloat16: true,
          total_updates: 30000}
  - name: bc0.02-bf16
    set: {cql.reward_scale: 4, cql.bc_weight: 0.02, sac.bfloat16: true, total_updates: 30000}
