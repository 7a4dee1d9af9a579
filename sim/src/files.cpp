#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <unistd.h>

#include <auvnav/sim/files.hpp>

namespace auvnav::sim {

void check_replaceable(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st) || std::filesystem::is_regular_file(st)) return;
  throw std::runtime_error(path.string() +
                           ": is there and is not a regular file (a device, folder or socket "
                           "is never replaced by a result)");
}

void check_input_file(const std::filesystem::path& path, const std::string& what,
                      std::uintmax_t max_bytes) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(st))
    throw std::runtime_error(path.string() + ": no such file (expected " + what + ")");
  if (!std::filesystem::is_regular_file(st))
    throw std::runtime_error(path.string() + ": is not a regular file (expected " + what +
                             "; a device, FIFO or folder is not read)");
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > max_bytes)
    throw std::runtime_error(path.string() + ": " + std::to_string(size) + " bytes, more than " +
                             std::to_string(max_bytes) + " for " + what);
}

std::string file_checksum(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path.string() + ": cannot open to check its checksum");
  std::uint64_t h = 14695981039346656037ull;  // FNV-1a 64-bit offset basis and prime
  char buffer[65536];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buffer[i]);
      h *= 1099511628211ull;
    }
    if (!in) break;
  }
  char text[32];
  std::snprintf(text, sizeof text, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return text;
}

void write_file_atomically(const std::filesystem::path& path, const std::string& content) {
  check_replaceable(path);
  const std::filesystem::path tmp = path.string() + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw std::runtime_error("cannot open " + tmp.string() +
                               " for writing: " + std::strerror(errno));
    }
    out << content;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      throw std::runtime_error("cannot write " + tmp.string() + ": " + std::strerror(errno));
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error("cannot rename " + tmp.string() + " to " + path.string() + ": " +
                             ec.message());
  }
}

}  // namespace auvnav::sim
