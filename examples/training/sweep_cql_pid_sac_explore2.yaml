# Session 7: the paper's mix of sources on session 5's setting (sweep_cql_sac_explore2_avg.yaml):
# pid_apf's flights beside sac's greedy and two exploring ones over the same 3000 tasks of
# train_dynamic.yaml (pid_apf and sac fail on different tasks: over 400 validation tasks the
# union of their successes is 393):
#   auvnav collect --suite examples/suites/train_dynamic.yaml \
#       --controllers pid_apf,sac,sac:explore=true,sac:explore=true:seed=1 --episodes 3000 \
#       --threads 2 --out out/data/pid_sac_explore2_dyn3000.h5
# Validated on 400 tasks of validation_dynamic.yaml. Seeds 1 and 2, one per rank:
#   mpirun -n 2 auvnav sweep examples/training/sweep_cql_pid_sac_explore2.yaml --out DIR
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/pid_sac_explore2_dyn3000.h5
seeds: [1, 2]
variants:
  - name: pidsacexplore2-bc0.1-avg-80k
    set: {total_updates: 80000, eval_every: 5000, sac.policy_average: 2.0e-4, validation.episodes: 400}
