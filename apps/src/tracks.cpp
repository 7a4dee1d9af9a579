#include "tracks.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>

#include <auvnav/missions/parallel.hpp>
#include <auvnav/sim/files.hpp>

#include "scene.hpp"

namespace auvnav::apps {

std::string base64(const unsigned char* data, std::size_t size) {
  static const char* const kDigits =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((size + 2) / 3 * 4);
  for (std::size_t i = 0; i < size; i += 3) {
    const unsigned v = (static_cast<unsigned>(data[i]) << 16) |
                       (i + 1 < size ? static_cast<unsigned>(data[i + 1]) << 8 : 0u) |
                       (i + 2 < size ? static_cast<unsigned>(data[i + 2]) : 0u);
    out += kDigits[(v >> 18) & 63];
    out += kDigits[(v >> 12) & 63];
    out += i + 1 < size ? kDigits[(v >> 6) & 63] : '=';
    out += i + 2 < size ? kDigits[v & 63] : '=';
  }
  return out;
}

namespace {

// float32 little-endian, as JavaScript's Float32Array reads it on every machine auvnav runs on.
std::string float32_base64(const std::vector<float>& values) {
  std::vector<unsigned char> bytes(values.size() * 4);
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &values[i], 4);
    for (int b = 0; b < 4; ++b)
      bytes[4 * i + static_cast<std::size_t>(b)] = static_cast<unsigned char>(bits >> (8 * b));
  }
  return base64(bytes.data(), bytes.size());
}

}  // namespace

nlohmann::json track_json(const std::string& controller, const missions::EpisodeResult& r) {
  std::vector<std::size_t> kept;
  const std::size_t n = r.trajectory.size();
  for (std::size_t i = 0; i < n; i += kTrackStride)
    kept.push_back(i);
  if (n > 0 && kept.back() != n - 1) kept.push_back(n - 1);
  const char* names[] = {"t", "x", "y", "z", "yaw", "pitch", "clearance"};
  std::vector<std::vector<float>> columns(7);
  for (const std::size_t i : kept) {
    const missions::StepRecord& s = r.trajectory[i];
    const double values[] = {s.state.time,         s.state.position.x(), s.state.position.y(),
                             s.state.position.z(), s.state.yaw,          s.state.pitch,
                             s.clearance};
    for (std::size_t c = 0; c < 7; ++c)
      columns[c].push_back(static_cast<float>(values[c]));
  }
  nlohmann::json j = {{"controller", controller},
                      {"status", missions::to_string(r.summary.status)},
                      {"detail", r.summary.detail},
                      {"targets_reached", r.summary.targets_reached},
                      {"min_clearance", r.summary.min_clearance},
                      {"samples", kept.size()},
                      {"stride", kTrackStride}};
  for (std::size_t c = 0; c < 7; ++c)
    j[names[c]] = float32_base64(columns[c]);
  // A collision ends the flight at the contact: its last point marks where.
  if (r.summary.status == missions::EpisodeStatus::collision && n > 0) {
    const sim::Vec3& p = r.trajectory.back().state.position;
    j["contact"] = {p.x(), p.y(), p.z()};
  }
  return j;
}

std::string track_file_name(int task) {
  char name[32];
  std::snprintf(name, sizeof name, "task-%04d.json", task);
  return name;
}

TaskFlights fly_task(const missions::ScenarioFamily& suite, int task,
                     const std::vector<std::string>& controllers,
                     const controllers::Registry& registry) {
  TaskFlights out{missions::generate_mission(suite, task), {}, 0.0};
  const maps::WorldMap world(out.mission.world);
  const auto vehicle = std::make_shared<const sim::Remus100>();
  for (const std::string& name : controllers) {
    auto c = registry.create_from_spec(name);
    out.flights.push_back(missions::run_episode(out.mission, *c, vehicle, world));
    out.longest = std::max(out.longest, out.flights.back().summary.sim_time);
  }
  return out;
}

void record_tracks(const missions::ScenarioFamily& suite,
                   const std::vector<std::string>& controllers,
                   const controllers::Registry& registry,
                   const std::vector<missions::EpisodeRecord>& records, int threads,
                   const std::string& dir) {
  std::map<int, std::map<std::string, missions::EpisodeStatus>> expected;
  for (const missions::EpisodeRecord& r : records)
    expected[r.task][r.controller] = r.summary.status;
  std::vector<int> tasks;
  for (const auto& [task, unused] : expected)
    tasks.push_back(task);
  std::filesystem::create_directories(dir);
  missions::ParallelSettings settings;
  settings.threads = threads;
  settings.label = "tracks";
  settings.unit = "tasks";
  missions::run_parallel(tasks.size(), settings, [&](std::size_t i) {
    const int task = tasks[i];
    const TaskFlights t = fly_task(suite, task, controllers, registry);
    nlohmann::json flights = nlohmann::json::array();
    for (std::size_t k = 0; k < controllers.size(); ++k) {
      const std::string& name = controllers[k];
      const missions::EpisodeStatus status = t.flights[k].summary.status;
      const auto want = expected[task].find(name);
      if (want != expected[task].end() && want->second != status)
        throw std::runtime_error("tracks: task " + std::to_string(task) + " flown by " + name +
                                 " ended " + missions::to_string(status) +
                                 " where the comparison had " + missions::to_string(want->second));
      flights.push_back(track_json(name, t.flights[k]));
    }
    const nlohmann::json file = {{"task", task},
                                 {"mission", t.mission.name},
                                 {"scene", scene_json(t.mission, t.longest, kSceneMaxVoxels, 80)},
                                 {"tracks", flights}};
    sim::write_file_atomically(std::filesystem::path(dir) / track_file_name(task), file.dump());
  });
}

}  // namespace auvnav::apps
