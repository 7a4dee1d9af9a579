# The shipped CQL policy: the paper's Table 2 (4 x 128, lr 1e-4, gamma 0.99, tau 0.01, target
# entropy -3, batch 256) and beta 5 (eq. 22), CQL(H) without the Lagrange variant, no entropy
# in the backup (CORL's default). 5 sampled actions of each kind rather than CORL's 10: the
# update costs about linearly in them, and this machine has minutes, not the paper's hours.
validation: {suite: ../suites/validation.yaml, episodes: 50}
seed: 1
total_updates: 30000
eval_every: 5000
checkpoint_every: 5000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256}
cql: {weight: 5, sampled_actions: 5, lagrange: false, backup_entropy: false}
