// Where auvnav's shipped data (the trained policies in models/, the suites in examples/suites/)
// is found at run time. One search order for every tool, so that an installed auvnav works from
// any directory and no source path is compiled into a library:
//   1. for models, the path as given, when it exists (relative to the working directory);
//   2. for models, the folder named by the environment variable AUVNAV_MODELS;
//   3. the data folder beside the running program: <program's folder>/../share/auvnav, which
//      `cmake --install` fills and the build tree links to the source tree's models/ and
//      examples/;
//   4. the data folder of the configured install prefix (CMAKE_INSTALL_PREFIX/share/auvnav), for
//      programs of one's own linked against an installed auvnav.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace auvnav::sim {

// The data folders of steps 3 and 4 that exist, in that order (duplicates removed).
std::vector<std::filesystem::path> data_folders();

// The places a model folder named `name` is looked for, in order (step 1 only for a path that
// exists; a leading "models/" is dropped for the others): `name`, $AUVNAV_MODELS/name,
// <data folder>/models/name. `name` may also be an absolute path, then it is the only place.
std::vector<std::filesystem::path> model_candidates(const std::string& name);

// A shipped data file by its path inside the data folder ("examples/suites/validation.yaml",
// "plot/plot_training.py"): the first data folder holding it (never the working directory, whose
// files of the same name are not the shipped ones); nullopt when none.
std::optional<std::filesystem::path> find_data_file(const std::string& relative);

}  // namespace auvnav::sim
