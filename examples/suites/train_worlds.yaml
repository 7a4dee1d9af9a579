# Training mix over every world family, for policies that see the sonar (auvnav-sonar): task k is
# a new task of member k % 9, drawn from this file's seed (the members' own seeds are not used,
# so no benchmark task is trained on). The members' step limits and currents are their own.
suite: train_worlds
episodes: 10000000
seed: 20261224
mix: [train.yaml, dynamic100.yaml, multi_target.yaml, walls100.yaml, pillars100.yaml,
      boxes100.yaml, seabed100.yaml, harbour100.yaml, mixed100.yaml]
