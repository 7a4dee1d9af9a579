#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <auvnav/maps/survey_import.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::maps {
namespace {

std::string where(const SurveyPoints& s, int line) {
  return s.source + ":" + std::to_string(line) + ": ";
}

// The first three numbers of a line whose separators are spaces, tabs or commas; nullopt when
// the line does not start with three numbers.
std::optional<Vec3> parse_point(std::string text) {
  std::replace(text.begin(), text.end(), ',', ' ');
  std::replace(text.begin(), text.end(), '\t', ' ');
  const char* p = text.c_str();
  double v[3];
  for (double& x : v) {
    char* end = nullptr;
    x = std::strtod(p, &end);
    if (end == p) return std::nullopt;
    if (*end != '\0' && *end != ' ') return std::nullopt;  // "12abc"
    p = end;
  }
  return Vec3(v[0], v[1], v[2]);
}

std::string text_of(double v) {
  std::ostringstream out;
  out.precision(10);
  out << v;
  return out.str();
}

void check_positive(double value, const char* what) {
  if (!(value > 0) || !std::isfinite(value))
    throw std::invalid_argument(std::string(what) + " = " + text_of(value) +
                                ": expected a positive, finite number of metres");
}

// The resolutions a mission's world may have, so that the file is one a mission can load (and
// cells of a micrometre are no survey's).
void check_resolution(double resolution) {
  if (!(resolution >= kMinMapResolution && resolution <= kMaxMapResolution))
    throw std::invalid_argument("resolution = " + text_of(resolution) + " m: expected " +
                                text_of(kMinMapResolution) + " to " + text_of(kMaxMapResolution) +
                                " m (the range of a mission's world.resolution)");
}

// An OcTree's keys reach 2^(depth - 1) cells either side of the origin on each axis; updateNode
// drops a point beyond them without a word, so a survey with one is refused, naming the first
// (and, with `below` > 0, the seabed that far below each point too).
void check_within_tree(const SurveyPoints& s, const octomap::OcTree& tree, double below) {
  const auto outside = [&](const Vec3& p) {
    octomap::OcTreeKey key;
    for (const double z : {p.z(), p.z() + below})
      if (!tree.coordToKeyChecked(
              octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                               static_cast<float>(z)),
              key))
        return true;
    return false;
  };
  std::size_t first = s.points.size(), count = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (!outside(s.points[i])) continue;
    if (count++ == 0) first = i;
  }
  if (count == 0) return;
  const double reach =
      tree.getResolution() * std::ldexp(1.0, static_cast<int>(tree.getTreeDepth()) - 1);
  const Vec3& p = s.points[first];
  throw std::runtime_error(
      where(s, s.lines[first]) + "the point (" + text_of(p.x()) + ", " + text_of(p.y()) + ", " +
      text_of(p.z()) + ") m NED" +
      (below > 0 ? ", with the seabed " + text_of(below) + " m below it," : std::string()) +
      " is outside what an OcTree of " + text_of(tree.getResolution()) + " m cells holds: -" +
      text_of(reach) + " to " + text_of(reach) + " m from the origin on each axis (" +
      std::to_string(count) + " of " + std::to_string(s.points.size()) +
      " points are outside it; shift the survey to a local origin, or choose a coarser "
      "resolution, up to " +
      text_of(kMaxMapResolution) + " m)");
}

// The evenly spaced values a grid's coordinate takes, from the points' values.
struct Axis {
  double min = 0, step = 0;
  int count = 0;
  int index_of(double v) const { return static_cast<int>(std::lround((v - min) / step)); }
};

Axis lattice_axis(const SurveyPoints& s, int coordinate, const char* name) {
  std::vector<double> values;
  for (const Vec3& p : s.points)
    values.push_back(p[coordinate]);
  std::sort(values.begin(), values.end());
  const double range = values.back() - values.front();
  const double tolerance = 1e-6 * std::max(1.0, range);
  int distinct = 1;
  for (std::size_t i = 1; i < values.size(); ++i)
    distinct += values[i] - values[i - 1] > tolerance ? 1 : 0;
  if (distinct < 2)
    throw std::runtime_error(s.source + ": a bathymetry grid needs at least two nodes along " +
                             name + " (every point has " + name + " = " +
                             std::to_string(values.front()) + ")");
  Axis a{values.front(), range / (distinct - 1), distinct};
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    const double v = s.points[i][coordinate];
    if (std::abs(a.min + a.index_of(v) * a.step - v) > 1e-3 * a.step)
      throw std::runtime_error(where(s, s.lines[i]) + name + " = " + std::to_string(v) +
                               " is off the grid (nodes every " + std::to_string(a.step) +
                               " m from " + std::to_string(a.min) + ")");
  }
  return a;
}

}  // namespace

SurveyPoints read_survey_points(const std::filesystem::path& file, VerticalAxis z) {
  SurveyPoints out;
  out.source = file.string();
  sim::check_input_file(file, "a survey file", UINTMAX_MAX);
  std::ifstream in(file);
  if (!in) throw std::runtime_error(out.source + ": cannot read the survey file");
  std::string text;
  bool header_allowed = true;
  for (int line = 1; std::getline(in, text); ++line) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const std::size_t first = text.find_first_not_of(" \t");
    if (first == std::string::npos || text[first] == '#') continue;
    const std::optional<Vec3> p = parse_point(text.substr(first));
    if (!p && header_allowed && text.find_first_of("0123456789") == std::string::npos) {
      header_allowed = false;  // "x,y,z" or "easting northing depth"
      continue;
    }
    header_allowed = false;
    if (!p)
      throw std::runtime_error(where(out, line) +
                               "expected three numbers (x y z in metres), got '" + text + "'");
    if (!p->allFinite())
      throw std::runtime_error(where(out, line) + "a coordinate is not finite: '" + text + "'");
    out.points.push_back(z == VerticalAxis::up ? Vec3(p->x(), p->y(), -p->z()) : *p);
    out.lines.push_back(line);
  }
  if (in.bad()) throw std::runtime_error(out.source + ": reading failed");
  if (out.points.empty()) throw std::runtime_error(out.source + ": no point in the file");
  return out;
}

std::unique_ptr<octomap::OcTree> octree_from_points(const SurveyPoints& survey, double resolution) {
  check_resolution(resolution);
  auto tree = std::make_unique<octomap::OcTree>(resolution);
  check_within_tree(survey, *tree, 0.0);
  for (const Vec3& p : survey.points)
    tree->updateNode(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                      static_cast<float>(p.z())),
                     true, true);
  tree->updateInnerOccupancy();
  return tree;
}

std::unique_ptr<octomap::OcTree> octree_from_grid(const SurveyPoints& survey, double resolution,
                                                  double thickness) {
  check_resolution(resolution);
  check_positive(thickness, "thickness");
  auto tree = std::make_unique<octomap::OcTree>(resolution);
  check_within_tree(survey, *tree, thickness);
  const Axis ax = lattice_axis(survey, 0, "x");
  const Axis ay = lattice_axis(survey, 1, "y");
  std::vector<int> line_of(static_cast<std::size_t>(ax.count) * ay.count, 0);
  std::vector<double> depth(line_of.size(), 0.0);
  for (std::size_t i = 0; i < survey.points.size(); ++i) {
    const Vec3& p = survey.points[i];
    const std::size_t k = static_cast<std::size_t>(ax.index_of(p.x())) * ay.count +
                          static_cast<std::size_t>(ay.index_of(p.y()));
    if (line_of[k] != 0)
      throw std::runtime_error(where(survey, survey.lines[i]) + "the node (" +
                               std::to_string(p.x()) + ", " + std::to_string(p.y()) +
                               ") was given already on line " + std::to_string(line_of[k]));
    line_of[k] = survey.lines[i];
    depth[k] = p.z();
  }
  for (std::size_t k = 0; k < line_of.size(); ++k) {
    if (line_of[k] != 0) continue;
    const double x = ax.min + static_cast<double>(k / ay.count) * ax.step;
    const double y = ay.min + static_cast<double>(k % ay.count) * ay.step;
    throw std::runtime_error(survey.source + ": the grid of " + std::to_string(ax.count) + " x " +
                             std::to_string(ay.count) + " nodes has no depth at (" +
                             std::to_string(x) + ", " + std::to_string(y) + ")");
  }
  // Bilinear between the four nodes around (x, y), clamped to the grid.
  const auto seabed = [&](double x, double y) {
    const auto cell = [](const Axis& a, double v, int& i) {
      const double f = std::clamp((v - a.min) / a.step, 0.0, a.count - 1.0);
      i = std::min(static_cast<int>(f), a.count - 2);
      return f - i;
    };
    int i = 0, j = 0;
    const double tx = cell(ax, x, i), ty = cell(ay, y, j);
    const auto d = [&](int a, int b) {
      return depth[static_cast<std::size_t>(a) * ay.count + static_cast<std::size_t>(b)];
    };
    return (1 - tx) * ((1 - ty) * d(i, j) + ty * d(i, j + 1)) +
           tx * ((1 - ty) * d(i + 1, j) + ty * d(i + 1, j + 1));
  };
  const auto key_of = [&](double x, double y, double z) {
    return tree->coordToKey(
        octomap::point3d(static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)));
  };
  const double x_max = ax.min + (ax.count - 1) * ax.step, y_max = ay.min + (ay.count - 1) * ay.step;
  const octomap::OcTreeKey lo = key_of(ax.min, ay.min, 0), hi = key_of(x_max, y_max, 0);
  for (unsigned kx = lo[0]; kx <= hi[0]; ++kx) {
    for (unsigned ky = lo[1]; ky <= hi[1]; ++ky) {
      octomap::OcTreeKey key(static_cast<octomap::key_type>(kx), static_cast<octomap::key_type>(ky),
                             0);
      const octomap::point3d centre = tree->keyToCoord(key);
      const double top = seabed(centre.x(), centre.y());
      const octomap::OcTreeKey first = key_of(centre.x(), centre.y(), top);
      const octomap::OcTreeKey last = key_of(centre.x(), centre.y(), top + thickness);
      for (unsigned kz = first[2]; kz <= last[2]; ++kz) {
        key[2] = static_cast<octomap::key_type>(kz);
        tree->updateNode(key, true, true);
      }
    }
  }
  tree->updateInnerOccupancy();
  return tree;
}

}  // namespace auvnav::maps
