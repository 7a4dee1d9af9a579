// Results files: written whole or not at all.
#pragma once

#include <filesystem>
#include <string>

#include <auvnav/sim/files.hpp>

#include "trials.hpp"

namespace auvnav::apps {

using sim::write_file_atomically;

// The trajectory of a trial as CSV: one row per control step, units in the header.
std::string trajectory_csv(const TrialResult& result);

}  // namespace auvnav::apps
