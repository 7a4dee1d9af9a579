# Mission files, scenario suites, the episode loop, metrics and results files.
auvnav_component(NAME missions
  SOURCES src/yaml_reader.cpp src/mission_file.cpp src/scenario.cpp src/world_families.cpp src/seabed_family.cpp src/episode.cpp src/results.cpp src/compare.cpp src/parallel.cpp
  PUBLIC_DEPS auvnav_controllers nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE_DEPS yaml-cpp)
