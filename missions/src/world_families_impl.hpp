// Internal: the generator's world families (world_families.cpp), used by scenario.cpp.
#pragma once

#include <auvnav/missions/scenario.hpp>

#include "yaml_reader.hpp"

namespace auvnav::missions::detail {

Vec3 uniform_in(const maps::Bounds& b, sim::Rng& rng);
// Where leg `leg` begins: the start, or the previous target.
inline Vec3 leg_start(const Mission& m, std::size_t leg) {
  return leg == 0 ? m.start.position : m.targets[leg - 1].target.position;
}
// A point on one of the straight legs (drawn at random), between fractions `from` and `to` of it.
Vec3 point_on_a_leg(const Mission& m, sim::Rng& rng, double from, double to);
// Adds the walls, pillars, pipes and boxes of the suite's families to mission `index`.
void add_world_families(const ScenarioFamily& f, int index, Mission& m);
// Builds the harbour of mission `index` and draws its targets inside the basin.
void add_harbour(const ScenarioFamily& f, int index, Mission& m);
// One harbour layout and its targets from `rng`; false (m's targets unusable) if they do not fit.
bool try_harbour(const ScenarioFamily& f, int index, sim::Rng& rng, Mission& m);
// Lays the seabed of mission `index` under its legs and sets the targets' depths above it.
void add_seabed(const ScenarioFamily& f, int index, Mission& m);
// Reads generate.walls / pillars / boxes / harbour / seabed; problems go to the reader.
void parse_world_families(YamlReader& r, const YAML::Node& generate, const maps::Bounds& bounds,
                          WorldFamilies& families);

}  // namespace auvnav::missions::detail
