# Session 7: session 5's setting (sweep_cql_sac_explore2_avg.yaml) with four critics instead of
# the twins (SAC-N's pessimism on top of CQL's: targets and the actor take the minimum of four),
# alone and with the dearer collision of sweep_cql_sac_explore2_penalty.yaml. Same data:
#   auvnav collect --suite examples/suites/train_dynamic.yaml \
#       --controllers sac,sac:explore=true,sac:explore=true:seed=1 --episodes 3000 --threads 2 \
#       --out out/data/sac_explore2_dyn3000.h5
# Validated on 400 tasks of validation_dynamic.yaml. Seed 2, one variant per rank:
#   mpirun -n 2 auvnav sweep examples/training/sweep_cql_sac_explore2_critics.yaml --out DIR
algorithm: cql
config: cql_dynamic.yaml
dataset: ../../out/data/sac_explore2_dyn3000.h5
seeds: [2]
variants:
  - name: sacexplore2-critics4-avg-80k
    set: {total_updates: 80000, eval_every: 5000, sac.policy_average: 2.0e-4, validation.episodes: 400,
          sac.critics: 4}
  - name: sacexplore2-critics4-penalty30k-avg-80k
    set: {total_updates: 80000, eval_every: 5000, sac.policy_average: 2.0e-4, validation.episodes: 400,
          sac.critics: 4, cql.collision_penalty: -30000}
