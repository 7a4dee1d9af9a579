// Results files: written whole or not at all.
#pragma once

#include <filesystem>
#include <string>

#include "trials.hpp"

namespace auvnav::apps {

// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a reader
// never sees half a file and a crash never destroys the previous one. Throws std::runtime_error
// naming the file on failure.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// The trajectory of a trial as CSV: one row per control step, units in the header.
std::string trajectory_csv(const TrialResult& result);

}  // namespace auvnav::apps
