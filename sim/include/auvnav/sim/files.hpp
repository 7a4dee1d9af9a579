// Files written whole or not at all. Lives in sim, the bottom layer, so that every folder (maps,
// missions, learning, apps) writes results the same way.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace auvnav::sim {

// Writes `content` to a temporary file beside `path`, then renames it over `path`, so a reader
// never sees half a file and a crash never destroys the previous one. Throws std::runtime_error
// naming the file on failure, and without writing when check_replaceable() refuses the path.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// Throws std::runtime_error naming `path` when something that is not a regular file is there (a
// device such as /dev/full, a folder, a socket): replacing it by rename would destroy it. Called
// before a result is written, and before long work whose result goes there.
void check_replaceable(const std::filesystem::path& path);

// Throws std::runtime_error naming `path` and `what` ("the mission file") unless it is a
// regular file of at most `max_bytes`: reading a FIFO waits for ever, /dev/zero never ends.
void check_input_file(const std::filesystem::path& path, const std::string& what,
                      std::uintmax_t max_bytes = std::uintmax_t(1) << 30);

// "fnv1a64:" and the 16 hex digits of the 64-bit FNV-1a hash of the file's bytes: a checksum that
// tells a file changed or damaged after it was written (not a defence against tampering).
// Throws std::runtime_error naming the file when it cannot be read.
std::string file_checksum(const std::filesystem::path& path);

}  // namespace auvnav::sim
