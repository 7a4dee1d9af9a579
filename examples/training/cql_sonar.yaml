# CQL on the sonar layout (auvnav-sonar) from pid_apf's and ompl_los's flights over every world family: a head per source, the critics choosing.
#   auvnav train-cql --dataset out/data/worlds_sonar_classic450.h5 --config examples/training/cql_sonar.yaml --out DIR
base: cql_heads.yaml
validation: {suite: ../suites/validation_worlds.yaml, episodes: 45}
heads:
  - [pid_apf, "pid_apf:action_noise=0.3:noise_hold=5", "pid_apf:action_noise=0.6:noise_hold=5:noise_seed=1"]
  - [ompl_los, "ompl_los:action_noise=0.3:noise_hold=5", "ompl_los:action_noise=0.6:noise_hold=5:noise_seed=1"]
