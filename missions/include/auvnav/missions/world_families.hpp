// World families of the suite generator beyond the paper's spheres: walls with an opening,
// pillar fields and pipes, boxes (hulls, blocks), harbours and seabeds. Each family is drawn from
// its own random stream of the task, so adding one to a suite leaves the draws of the others
// unchanged.
#pragma once

#include <string>
#include <vector>

#include <auvnav/maps/shapes.hpp>
#include <auvnav/sim/rng.hpp>

namespace auvnav::missions {

struct Range {
  double lo = 0.0, hi = 0.0;
  double draw(sim::Rng& rng) const { return rng.uniform(lo, hi); }
};

// Walls across the legs: vertical slabs spanning the workspace (floor to ceiling, side to side),
// each with one opening off the straight line that the vehicle must find.
struct WallsFamily {
  int count = 0;                    // walls per task, on the legs in turn
  Range thickness{0.5, 1.5};        // m
  Range opening_width{6, 8};        // m, horizontal
  Range opening_height{6, 8};       // m, for windows
  Range opening_offset{8, 16};      // m from the straight line to the opening's centre
  Range window_depth_offset{0, 6};  // m above or below the line's depth at the wall, windows
  enum class Opening { door, window, either } opening = Opening::either;
};

// Vertical pillars (piles) spanning the workspace's height, and horizontal pipes across the legs.
struct PillarsFamily {
  int count = 0;                // vertical pillars
  int on_path = 0;              // of them centred on the straight legs
  Range radius{0.5, 1.5};       // m
  int pipes = 0;                // horizontal pipes across the legs
  Range pipe_radius{0.5, 1.0};  // m
  double min_gap = 4.0;         // m of water between any two pillars' surfaces
};

// Boxes of random size and yaw (moored hulls, blocks, wrecks).
struct BoxesFamily {
  int count = 0;
  int on_path = 0;                                 // of them centred on the straight legs
  Range length{4, 12}, width{2, 5}, height{2, 5};  // m, full sizes
};

// A harbour: a breakwater across the first leg with an entrance, a quay at the far side, piers of
// pillars out from the quay, moored hulls beside them, and the targets inside the basin.
struct HarbourFamily {
  bool enabled = false;
  Range breakwater_distance{12, 18};  // m from the start to the breakwater
  Range basin_depth{34, 44};          // m from the breakwater to the quay
  Range entrance_width{6, 9};         // m
  Range entrance_offset{6, 14};       // m from the start's line to the entrance's centre
  int piers = 2;
  int pillars_per_pier = 4;
  double pillar_radius = 0.5;  // m
  int hulls = 2;
};

// A seabed under the legs (maps::Seabed): a flat bottom with a ridge across every leg whose crest
// rises above the straight line, mounds beside the legs, rocks (spheres half sunk in the bottom)
// on the crests, and the targets a little above the bottom, so that the vehicle must climb and
// descend.
struct SeabedFamily {
  bool enabled = false;
  Range depth{24, 30};           // m (NED z) of the flat bottom
  Range target_altitude{4, 7};   // m of the targets above the bottom below them
  Range ridge_climb{2, 6};       // m (at least) the crest rises above the straight line it crosses
  Range ridge_slope{0.3, 0.6};   // the ridge's steepest flank (rise over run): sets its width
  Range ridge_length{40, 80};    // m, along the crest
  Range ridge_yaw_deg{-30, 30};  // from square across the leg
  int mounds = 6;                // beside the legs
  Range mound_height{1, 3}, mound_width{1.5, 3};  // m
  int rocks = 4;                                  // on the crests
  Range rock_radius{1, 2.5};                      // m
};

struct WorldFamilies {
  WallsFamily walls;
  PillarsFamily pillars;
  BoxesFamily boxes;
  HarbourFamily harbour;
  SeabedFamily seabed;
  bool any() const {
    return walls.count > 0 || pillars.count > 0 || pillars.pipes > 0 || boxes.count > 0 ||
           harbour.enabled || seabed.enabled;
  }
};

}  // namespace auvnav::missions
