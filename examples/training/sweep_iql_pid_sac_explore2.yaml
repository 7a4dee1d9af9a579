# Session 8: IQL on the paper's mix, pid_apf's flights beside sac's greedy and exploring ones
# over the same 3000 tasks of train_dynamic.yaml (4.38M steps):
#   auvnav collect --suite examples/suites/train_dynamic.yaml \
#       --controllers pid_apf,sac,sac:explore=true,sac:explore=true:seed=1 --episodes 3000 \
#       --threads 2 --out out/data/pid_sac_explore2_dyn3000.h5
# The IQL paper's MuJoCo setting, and its AntMaze one (expectile 0.9, temperature 10), which
# picks among the logged actions more sharply. One run per rank:
#   mpirun -n 2 auvnav sweep examples/training/sweep_iql_pid_sac_explore2.yaml --out DIR
algorithm: cql
config: iql_dynamic.yaml
dataset: ../../out/data/pid_sac_explore2_dyn3000.h5
seeds: [1]
variants:
  - name: pidsac-iql-e0.7-t3
    set: {iql.expectile: 0.7, iql.temperature: 3}
  - name: pidsac-iql-e0.9-t10
    set: {iql.expectile: 0.9, iql.temperature: 10}
