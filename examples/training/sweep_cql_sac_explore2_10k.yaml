# Session 6: sweep_cql_sac_explore2_avg.yaml on three times as many tasks: sac's greedy flights
# and two exploring ones over 10000 tasks of train_dynamic.yaml (its first 3000 are the
# 3000-task set's):
#   auvnav collect --suite examples/suites/train_dynamic.yaml \
#       --controllers sac,sac:explore=true,sac:explore=true:seed=1 --episodes 10000 --threads 2 \
#       --out out/data/sac_explore2_dyn10000.h5
# Validated on 400 tasks of validation_dynamic.yaml (100-task figures move by +-5 points).
# Seeds 1 and 2, one per rank:
#   mpirun -n 2 auvnav sweep examples/training/sweep_cql_sac_explore2_10k.yaml --out DIR
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_explore2_dyn10000.h5
seeds: [1, 2]
variants:
  - name: sacexplore2-10k-bc0.1-avg-80k
    set: {total_updates: 80000, eval_every: 5000, sac.policy_average: 2.0e-4, validation.episodes: 400}
