// A mission's world as JSON for the figures (scene.json): what apps/plot/scene_drawing.py draws
// under the tracks of `auvnav run` (DIR/scene.json) and `auvnav compare` (trajectories/scene.json).
// The keys are described in docs/mission-format.md, "Figures".
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include <auvnav/maps/geometry.hpp>
#include <auvnav/missions/mission.hpp>

namespace auvnav::apps {

// Map-file cells are merged into coarser cubes beyond this many (maps::occupied_cubes), so that a
// large map still draws in seconds.
inline constexpr std::size_t kSceneMaxVoxels = 20000;

// The scene of a mission: start, targets with their capture radii, workspace bounds, static
// shapes, the occupied cells of its map files as cubes (at most `max_voxels` over all files), and
// each moving sphere's track sampled over [0, duration] s (the flight's time; at least 1 s), the
// seabed on a grid of at most `seabed_nodes` a side. Throws what maps::load_octree throws for a
// map file it cannot read.
nlohmann::json scene_json(const missions::Mission& mission, double duration,
                          std::size_t max_voxels = kSceneMaxVoxels, int seabed_nodes = 200);

// A scene as text: one key a line, each element of a list of lists or objects on a line of its
// own, each compact (JSON, read by any parser).
std::string scene_text(const nlohmann::json& scene);

// Writes scene_text(scene_json(mission, duration)) to `path` with sim::write_file_atomically.
void write_scene(const std::filesystem::path& path, const missions::Mission& mission,
                 double duration);

// A terrain as the scene's "seabed" entry: depth_at(x, y) (NED depth of the seabed, m; NaN where
// there is none) sampled on an even grid over the bounds' x-y rectangle, at most `max_nodes` a
// side: {"x0", "y0", "cell", "depth": [[...]]}, depth[i][j] at (x0 + i cell, y0 + j cell), i along
// north, j along east, NaN written as null.
nlohmann::json seabed_json(const maps::Bounds& bounds,
                           const std::function<double(double, double)>& depth_at,
                           int max_nodes = 200);

}  // namespace auvnav::apps
