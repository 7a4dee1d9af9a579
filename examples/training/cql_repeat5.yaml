# CQL on decisions held 5 steps, as the shipped SAC flies (action_repeat 5): the dataset's 0.1 s
# steps are grouped five at a time (learning/dataset.hpp group_decisions: the mean applied
# increment, the summed reward), so Q looks 160 decisions ahead instead of 800 steps, and the
# policy holds each decision 5 steps when it flies. Otherwise as cql.yaml: the paper's Table 2,
# beta 5 (eq. 22), CQL(H) without the Lagrange variant, no entropy in the backup, 5 sampled
# actions of each kind, 5k updates of behaviour cloning first, rewards x 20.
validation: {suite: ../suites/validation.yaml, episodes: 50}
seed: 1
total_updates: 40000
eval_every: 2500
checkpoint_every: 2500
threads: 1
sac: {hidden: 128, layers: 4, actor_lr: 1.0e-4, critic_lr: 1.0e-4, alpha_lr: 1.0e-4, gamma: 0.99,
      tau: 0.01, target_entropy: -3, batch: 256, action_repeat: 5}
cql: {weight: 5, sampled_actions: 5, lagrange: false, backup_entropy: false, bc_steps: 5000,
      reward_scale: 20}
