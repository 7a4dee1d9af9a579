# The shipped CQL policy: the paper's Table 2 (4 x 128, lr 1e-4, gamma 0.99, tau 0.01, target
# entropy -3, batch 256) and beta 5 (eq. 22), CQL(H) without the Lagrange variant, no entropy
# in the backup (CORL's default). 5 sampled actions of each kind rather than CORL's 10: the
# update costs about linearly in them, and this machine has minutes, not the paper's hours.
# Two choices session 2's runs forced (docs/experiments/cql-session2):
# - the actor clones the logged actions for its first 5k updates (the CQL authors' warm start);
# - rewards x 20 (reward_scale): with ours (about 0.02 a step) beta 5 outweighed the Bellman
#   error a hundredfold, Q(s, pi(s)) settled about 7 below Q(s, a_data) everywhere and the whole
#   Q fell to -100 x 7 (-685 after 13k updates), so the actor's gradient meant nothing.
validation: {suite: ../suites/validation.yaml, episodes: 50}
seed: 1
total_updates: 15000
eval_every: 2500
checkpoint_every: 2500
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256}
cql: {weight: 5, sampled_actions: 5, lagrange: false, backup_entropy: false, bc_steps: 5000,
      reward_scale: 20}
