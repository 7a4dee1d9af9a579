# The shipped CQL policy: the paper's Table 2 (4 x 128, lr 1e-4, gamma 0.99, tau 0.01, target
# entropy -3, batch 256) and beta 5 (eq. 22), CQL(H) without the Lagrange variant, no entropy
# in the backup (CORL's default). 5 sampled actions of each kind rather than CORL's 10: the
# update costs about linearly in them, and this machine has minutes, not the paper's hours.
# The actor clones the logged actions for its first 10k updates (the CQL authors' warm start):
# without it the policy's actions stayed off the data's and Q(s, pi(s)) fell without bound
# (-780 after 35k updates in session 2's first run, where returns lie in [-40, 10]).
validation: {suite: ../suites/validation.yaml, episodes: 50}
seed: 1
total_updates: 25000
eval_every: 5000
checkpoint_every: 5000
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256}
cql: {weight: 5, sampled_actions: 5, lagrange: false, backup_entropy: false, bc_steps: 10000}
