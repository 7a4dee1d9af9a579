// Results files of one episode: the trajectory as CSV and the summary as JSON.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include <auvnav/missions/episode.hpp>

namespace auvnav::missions {

// One row per control step, units in the header; with a sonar, its latest scan's ranges follow
// as sonar_0 ... sonar_{N-1} (m, beam order of maps/sonar.hpp, max_range where nothing returned).
std::string trajectory_csv(const EpisodeResult& result);

// Status, targets reached, collisions, minimum clearance, path length, steps, simulated time and
// controller compute time per step, plus what identifies the run (mission, controller, seed).
nlohmann::json summary_json(const EpisodeResult& result, const Mission& mission,
                            const std::string& controller);

// Writes trajectory.csv and summary.json into `dir` (created if needed), each atomically.
void write_episode(const std::filesystem::path& dir, const EpisodeResult& result,
                   const Mission& mission, const std::string& controller);

}  // namespace auvnav::missions
