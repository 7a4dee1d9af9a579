// Files written whole or not at all. Lives in sim, the bottom layer, so that every folder (maps,
// missions, learning, apps) writes results the same way.
#pragma once

#include <filesystem>
#include <string>

namespace auvnav::sim {

// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a reader
// never sees half a file and a crash never destroys the previous one. Throws std::runtime_error
// naming the file on failure.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace auvnav::sim
