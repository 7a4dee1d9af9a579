// compare --trajectories all: every task's flights, compactly, for auvnav report (tracks/).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <auvnav/controllers/registry.hpp>
#include <auvnav/missions/compare.hpp>
#include <auvnav/missions/episode.hpp>
#include <auvnav/missions/scenario.hpp>

namespace auvnav::apps {

// Every how many control steps a recorded track keeps a sample (its last step always): 0.5 s at
// the REMUS 100's 0.1 s step, finer than a hull length at cruise.
inline constexpr int kTrackStride = 5;

// One flight as the report draws it: status, the contact point of a collision, and the columns
// t, x, y, z, yaw, pitch, clearance every kTrackStride steps as little-endian float32 in base64.
nlohmann::json track_json(const std::string& controller, const missions::EpisodeResult& result);

// A task flown again by every controller, in the order given: the flights a comparison made, bit
// for bit, and the longest flight's time (the moving spheres' tracks are sampled over it).
struct TaskFlights {
  missions::Mission mission;
  std::vector<missions::EpisodeResult> flights;
  double longest = 0.0;  // s
};
TaskFlights fly_task(const missions::ScenarioFamily& suite, int task,
                     const std::vector<std::string>& controllers,
                     const controllers::Registry& registry);

// Flies every task of `records` again with every controller (on `threads` threads; the flights
// are the compared ones, bit for bit) and writes DIR/task-KKKK.json: the task's scene and one
// track_json a controller, in `controllers`' order. Throws std::runtime_error naming the task and
// controller when a flight ends otherwise than `records` say.
void record_tracks(const missions::ScenarioFamily& suite,
                   const std::vector<std::string>& controllers,
                   const controllers::Registry& registry,
                   const std::vector<missions::EpisodeRecord>& records, int threads,
                   const std::string& dir);

// The file of task k in a tracks/ folder.
std::string track_file_name(int task);

// base64 (RFC 4648, padded) of raw bytes.
std::string base64(const unsigned char* data, std::size_t size);

}  // namespace auvnav::apps
