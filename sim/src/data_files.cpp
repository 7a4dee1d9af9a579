#include <cstdlib>
#include <system_error>

#include <auvnav/sim/data_files.hpp>

namespace auvnav::sim {
namespace {

namespace fs = std::filesystem;

fs::path program_folder() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

std::string without_models_prefix(const std::string& name) {
  const std::string prefix = "models/";
  return name.compare(0, prefix.size(), prefix) == 0 ? name.substr(prefix.size()) : name;
}

}  // namespace

std::vector<fs::path> data_folders() {
  std::vector<fs::path> folders;
  const auto add = [&folders](const fs::path& f) {
    std::error_code ec;
    if (!fs::is_directory(f, ec)) return;
    const fs::path canonical = fs::weakly_canonical(f, ec);
    for (const fs::path& known : folders)
      if (fs::equivalent(known, canonical, ec)) return;
    folders.push_back(canonical);
  };
  const fs::path program = program_folder();
  if (!program.empty()) add(program / AUVNAV_PROGRAM_TO_DATA);
  add(AUVNAV_INSTALLED_DATA);
  return folders;
}

std::vector<fs::path> model_candidates(const std::string& name) {
  const fs::path given(name);
  std::error_code ec;
  if (given.is_absolute()) return {given};
  std::vector<fs::path> places;
  if (fs::exists(given, ec)) places.push_back(given);
  const std::string inner = without_models_prefix(name);
  if (const char* env = std::getenv("AUVNAV_MODELS"); env && *env)
    places.push_back(fs::path(env) / inner);
  for (const fs::path& folder : data_folders())
    places.push_back(folder / "models" / inner);
  return places;
}

std::optional<fs::path> find_data_file(const std::string& relative) {
  std::error_code ec;
  for (const fs::path& folder : data_folders())
    if (fs::exists(folder / relative, ec)) return folder / relative;
  return std::nullopt;
}

}  // namespace auvnav::sim
