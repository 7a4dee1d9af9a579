# Validation mix for training over every world family: the members of train_worlds.yaml, another
# seed (held out from training and from the benchmark suites alike).
suite: validation_worlds
episodes: 90
seed: 20261225
mix: [train.yaml, dynamic100.yaml, multi_target.yaml, walls100.yaml, pillars100.yaml,
      boxes100.yaml, seabed100.yaml, harbour100.yaml, mixed100.yaml]
