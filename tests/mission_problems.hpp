// What a mission file's text is refused with, for the tests that check what its problems name.
#pragma once

#include <string>
#include <vector>

#include <auvnav/missions/mission.hpp>

namespace auvnav::missions::test_support {

// The problems of `yaml` read as the mission file "bad.yaml"; none if it parses.
inline std::vector<std::string> problems_of(const std::string& yaml) {
  try {
    parse_mission(yaml, "bad.yaml");
  } catch (const MissionError& e) {
    return e.problems();
  }
  return {};
}

inline bool mentions(const std::vector<std::string>& problems, const std::string& text) {
  for (const std::string& p : problems) {
    if (p.find(text) != std::string::npos) return true;
  }
  return false;
}

}  // namespace auvnav::missions::test_support
