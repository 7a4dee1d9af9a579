# The paper's MDP, SAC, datasets, CQL and policy controllers: the only folder that uses LibTorch.
auvnav_component(NAME learning PUBLIC_DEPS auvnav_missions auvnav_dep::torch)
