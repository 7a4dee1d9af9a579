# A few seconds of offline training, for the command-line tests (algorithm from the command).
base: ../../examples/training/cql_heads.yaml
validation: {suite: ../../examples/suites/validation.yaml, episodes: 1}
total_updates: 40
eval_every: 20
checkpoint_every: 20
heads: null
algorithm: null
sac: {hidden: 16, layers: 2, batch: 32, policy_average: 0.1}
cql: {sampled_actions: 2, bc_steps: 10}
lr_schedule: {kind: steps, at: [30], actor_lr: [3.0e-5], critic_lr: [3.0e-5]}
