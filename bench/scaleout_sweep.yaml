# bench/scaleout.sh: two short SAC runs (seeds 1 and 2) of the shipped config, for the sweep's
# throughput with one and with two ranks.
algorithm: sac
config: ../examples/training/sac.yaml
seeds: [1, 2]
variants:
  - name: short
    set: {total_env_steps: 30000, start_steps: 5000, eval_every: 30000, checkpoint_every: 30000,
          validation.episodes: 4}
