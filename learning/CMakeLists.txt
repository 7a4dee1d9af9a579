# Learning: the paper's MDP, the networks, the actor-critic algorithms, datasets, the trainer and
# the policy controllers; the only folder that uses LibTorch. Arranged by concern (docs/learning.md):
#   mdp/       observation layouts, reward, environment
#   nn/        networks; the hand-written passes, flat Adam, batch shards, allocator (src/nn:
#              private)
#   agents/    the actor-critic core and one class per algorithm (SAC, CQL, IQL, BC)
#   data/      datasets, collection, replay
#   training/  the one trainer and its online and offline tasks
#   policies/  policy folders, the greedy policy, critic choice and the learned controllers
set(mdp src/mdp/observation.cpp src/mdp/reward.cpp src/mdp/environment.cpp)
set(nn src/nn/allocator.cpp src/nn/networks.cpp src/nn/actor_pass.cpp src/nn/critic_pass.cpp
       src/nn/flat_adam.cpp src/nn/batch_shards.cpp)
set(agents src/agents/settings.cpp src/agents/actor_heads.cpp src/agents/actor_critic.cpp
           src/agents/algorithm.cpp src/agents/sac.cpp src/agents/cql.cpp src/agents/iql.cpp
           src/agents/behaviour_cloning.cpp)
set(data src/data/replay.cpp src/data/dataset.cpp src/data/merge.cpp src/data/collect.cpp)
set(training src/training/config_reading.cpp src/training/trainer.cpp src/training/evaluation.cpp
             src/training/online.cpp src/training/online_config.cpp src/training/offline_data.cpp
             src/training/offline.cpp src/training/offline_config.cpp)
set(policies src/policies/policy_folder.cpp src/policies/greedy_policy.cpp
             src/policies/critic_choice.cpp src/policies/folder_switch.cpp src/policies/policy_controller.cpp
             src/policies/selector_controller.cpp src/policies/torchscript.cpp)
auvnav_component(NAME learning
  SOURCES ${mdp} ${nn} ${agents} ${data} ${training} ${policies}
  PUBLIC_DEPS auvnav_missions auvnav_dep::torch
  PRIVATE_DEPS yaml-cpp auvnav_dep::hdf5)
# The private headers (src/nn/*.hpp, src/training/*.hpp), for this library and, in the build
# tree only, for the tests and benchmarks that check the kernels.
target_include_directories(auvnav_learning PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set(AUVNAV_LEARNING_PRIVATE_INCLUDE ${CMAKE_CURRENT_SOURCE_DIR}/src CACHE INTERNAL "")
# LibTorch's headers are not ours to keep warning-free.
target_compile_options(auvnav_learning PRIVATE -Wno-old-style-cast -Wno-shadow -Wno-conversion)
# Adam's loop is only vectorized when sqrt need not set errno.
set_source_files_properties(src/nn/flat_adam.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ftree-vectorize")
