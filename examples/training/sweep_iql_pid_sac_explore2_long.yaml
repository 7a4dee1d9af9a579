# Session 8: sweep_iql_pid_sac_explore2.yaml's MuJoCo setting for longer (its validation was
# still rising at 80k updates), beside a sharper temperature at the same expectile. One run
# per rank:
#   mpirun -n 2 auvnav sweep examples/training/sweep_iql_pid_sac_explore2_long.yaml --out DIR
algorithm: cql
config: iql_dynamic.yaml
dataset: ../../out/data/pid_sac_explore2_dyn3000.h5
seeds: [1]
variants:
  - name: pidsac-iql-e0.7-t3-300k
    set: {total_updates: 300000, eval_every: 10000, checkpoint_every: 10000, iql.temperature: 3}
  - name: pidsac-iql-e0.7-t10-300k
    set: {total_updates: 300000, eval_every: 10000, checkpoint_every: 10000, iql.temperature: 10}
