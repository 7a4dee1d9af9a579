# The paper's MDP, SAC, datasets, CQL and policy controllers: the only folder that uses LibTorch.
auvnav_component(NAME learning
  SOURCES src/allocator.cpp src/observation.cpp src/reward.cpp src/environment.cpp src/networks.cpp src/actor_pass.cpp src/critic_pass.cpp src/flat_adam.cpp src/greedy_policy.cpp src/critic_choice.cpp src/replay.cpp
          src/sac.cpp src/policy_controller.cpp src/selector_controller.cpp src/train_sac.cpp src/dataset.cpp src/collect.cpp src/train_cql.cpp src/torchscript.cpp
  PUBLIC_DEPS auvnav_missions auvnav_dep::torch
  PRIVATE_DEPS yaml-cpp auvnav_dep::hdf5)
target_compile_definitions(auvnav_learning PRIVATE AUVNAV_DATA_DIR="${PROJECT_SOURCE_DIR}")
# LibTorch's headers are not ours to keep warning-free.
target_compile_options(auvnav_learning PRIVATE -Wno-old-style-cast -Wno-shadow -Wno-conversion)
# Adam's loop is only vectorized when sqrt need not set errno.
set_source_files_properties(src/flat_adam.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno;-ftree-vectorize")
