# Session 4's CQL base: models/cql's settings (cql_bc.yaml), validated on the dynamic scenes'
# family (validation_dynamic.yaml: dynamic100's generator, another seed), so that runs are
# chosen on the kind of task they are tested on without looking at dynamic100 itself.
validation: {suite: ../suites/validation_dynamic.yaml, episodes: 100}
seed: 1
total_updates: 30000
eval_every: 2500
checkpoint_every: 2500
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256, action_repeat: 5, bfloat16: true}
cql: {weight: 5, sampled_actions: 5, lagrange: false, backup_entropy: false, bc_steps: 5000,
      reward_scale: 4, bc_weight: 0.1}
