#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <hdf5.h>
#include <map>
#include <optional>
#include <stdexcept>
#include <unistd.h>

#include <auvnav/learning/data/dataset.hpp>
#include <auvnav/learning/mdp/environment.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::learning {
namespace {

namespace fs = std::filesystem;

// Owns one HDF5 identifier and closes it with the matching function.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t)) : id_(id), close_(close) {}
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() {
    if (id_ >= 0) close_(id_);
  }
  operator hid_t() const { return id_; }
  bool ok() const { return id_ >= 0; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

// h5py reads an 8-bit enum {FALSE, TRUE} as numpy bool: D4RL's terminals and timeouts.
hid_t bool_type() {
  const hid_t t = H5Tenum_create(H5T_NATIVE_INT8);
  const signed char no = 0, yes = 1;
  H5Tenum_insert(t, "FALSE", &no);
  H5Tenum_insert(t, "TRUE", &yes);
  return t;
}

class Writer {
 public:
  Writer(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}

  template <class T>
  void array(const std::string& key, hid_t type, const std::vector<T>& v, hsize_t width = 0) {
    const hsize_t rows = width ? v.size() / width : v.size();
    const hsize_t dims[2] = {rows, width};
    Handle space(H5Screate_simple(width ? 2 : 1, dims, nullptr), H5Sclose);
    Handle links(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    H5Pset_create_intermediate_group(links, 1);
    Handle set(H5Dcreate2(file_, key.c_str(), type, space, links, H5P_DEFAULT, H5P_DEFAULT),
               H5Dclose);
    if (!set.ok() ||
        (!v.empty() && H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0))
      throw std::runtime_error(path_ + ": cannot write " + key);
  }

  void text(const std::string& key, const std::string& value) {
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type, std::max<std::size_t>(value.size(), 1));
    Handle space(H5Screate(H5S_SCALAR), H5Sclose);
    Handle links(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
    H5Pset_create_intermediate_group(links, 1);
    Handle set(H5Dcreate2(file_, key.c_str(), type, space, links, H5P_DEFAULT, H5P_DEFAULT),
               H5Dclose);
    if (!set.ok() || H5Dwrite(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, value.c_str()) < 0)
      throw std::runtime_error(path_ + ": cannot write " + key);
  }

 private:
  hid_t file_;
  std::string path_;
};

class Reader {
 public:
  Reader(hid_t file, std::string path) : file_(file), path_(std::move(path)) {}

  bool has(const std::string& key) const {
    // Check each level: H5Lexists fails on a missing intermediate group.
    std::size_t pos = 0;
    while ((pos = key.find('/', pos + 1)) != std::string::npos)
      if (H5Lexists(file_, key.substr(0, pos).c_str(), H5P_DEFAULT) <= 0) return false;
    return H5Lexists(file_, key.c_str(), H5P_DEFAULT) > 0;
  }

  // Reads `key` as `type` into v; checks rank and, when given, the row width.
  template <class T>
  std::vector<T> array(const std::string& key, hid_t type, hsize_t width, hsize_t* rows) const {
    if (!has(key)) throw std::runtime_error(path_ + ": missing key '" + key + "'");
    Handle set(H5Dopen2(file_, key.c_str(), H5P_DEFAULT), H5Dclose);
    Handle space(H5Dget_space(set), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space);
    hsize_t dims[2] = {0, 0};
    const int want = width ? 2 : 1;
    if (rank != want || H5Sget_simple_extent_dims(space, dims, nullptr) < 0 ||
        (width && dims[1] != width)) {
      throw std::runtime_error(path_ + ": key '" + key + "' has shape " + shape(rank, dims) +
                               ", expected (N" + (width ? ", " + std::to_string(width) : "") + ")");
    }
    *rows = dims[0];
    std::vector<T> v(static_cast<std::size_t>(dims[0] * (width ? width : 1)));
    if (!v.empty() && H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
      throw std::runtime_error(path_ + ": cannot read key '" + key + "' as the expected type");
    return v;
  }

  // Booleans stored as h5py's enum, or as any integer or float type (0 = false).
  std::vector<std::uint8_t> flags(const std::string& key, hsize_t* rows) const {
    if (!has(key)) throw std::runtime_error(path_ + ": missing key '" + key + "'");
    Handle set(H5Dopen2(file_, key.c_str(), H5P_DEFAULT), H5Dclose);
    Handle stored(H5Dget_type(set), H5Tclose);
    if (H5Tget_class(stored) == H5T_ENUM) {
      Handle type(bool_type(), H5Tclose);
      return array<std::uint8_t>(key, type, 0, rows);
    }
    return array<std::uint8_t>(key, H5T_NATIVE_UINT8, 0, rows);
  }

  std::string text(const std::string& key) const {
    if (!has(key)) throw std::runtime_error(path_ + ": missing key '" + key + "'");
    Handle set(H5Dopen2(file_, key.c_str(), H5P_DEFAULT), H5Dclose);
    Handle stored(H5Dget_type(set), H5Tclose);
    Handle space(H5Dget_space(set), H5Sclose);
    if (H5Tget_class(stored) != H5T_STRING || H5Sget_simple_extent_npoints(space) != 1)
      throw std::runtime_error(path_ + ": key '" + key + "' is not one string");
    if (H5Tis_variable_str(stored) > 0) {  // as h5py writes a Python str
      Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
      H5Tset_size(type, H5T_VARIABLE);
      H5Tset_cset(type, H5Tget_cset(stored));
      char* p = nullptr;
      if (H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &p) < 0 || p == nullptr)
        throw std::runtime_error(path_ + ": cannot read key '" + key + "'");
      std::string s(p);
      H5free_memory(p);
      return s;
    }
    std::string s(H5Tget_size(stored), '\0');
    Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(type, s.size());
    if (H5Dread(set, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()) < 0)
      throw std::runtime_error(path_ + ": cannot read key '" + key + "'");
    s.resize(std::strlen(s.c_str()));
    return s;
  }

 private:
  static std::string shape(int rank, const hsize_t* dims) {
    std::string s = "(";
    for (int i = 0; i < rank && i < 2; ++i)
      s += (i ? ", " : "") + std::to_string(dims[i]);
    return s + (rank > 2 ? ", ...)" : ")");
  }

  hid_t file_;
  std::string path_;
};

void require_rows(const std::string& path, const std::string& key, hsize_t got, hsize_t want) {
  if (got != want)
    throw std::runtime_error(path + ": key '" + key + "' has " + std::to_string(got) +
                             " rows, 'rewards' has " + std::to_string(want));
}

template <class T>
void require_finite(const std::string& path, const std::string& key, const std::vector<T>& v,
                    std::size_t width) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i]))
      throw std::runtime_error(path + ": key '" + key + "' row " + std::to_string(i / width) +
                               " is not finite (" + std::to_string(v[i]) + ")");
}

// Each transition's infos/source and infos/episode_id are its episode's: the offline trainer
// indexes per-source tables by the former.
// Each episode's rows carry its id and source, its return is the sum of its rewards, it is a
// success exactly when its status says so, and no id comes twice: a file edited or assembled by
// hand that contradicts itself is refused before it trains.
void require_rows_match_episodes(const std::string& path, const Dataset& d) {
  std::map<std::int64_t, std::size_t> row_of_id;
  for (std::size_t i = 0; i < d.episodes.size(); ++i) {
    const DatasetEpisode& e = d.episodes[i];
    const std::string row = "episodes row " + std::to_string(i);
    if (auto [at, fresh] = row_of_id.emplace(e.id, i); !fresh)
      throw std::runtime_error(path + ": key 'episodes/id': " + row + " repeats episode " +
                               std::to_string(e.id) + " of row " + std::to_string(at->second));
    const bool succeeded = e.status == static_cast<std::int32_t>(missions::EpisodeStatus::success);
    if (e.success != succeeded)
      throw std::runtime_error(path + ": key 'episodes/success': " + row + " says " +
                               (e.success ? "1" : "0") + " but its status is " +
                               missions::to_string(static_cast<missions::EpisodeStatus>(e.status)));
    double sum = 0, size = 0;
    for (std::int64_t r = e.first; r < e.first + e.steps; ++r) {
      const auto k = static_cast<std::size_t>(r);
      if (d.step_sources[k] != e.source || d.episode_ids[k] != e.id)
        throw std::runtime_error(path + ": key 'infos/source' or 'infos/episode_id' row " +
                                 std::to_string(r) + " is not its episode's (episode " +
                                 std::to_string(e.id) + ", source " + std::to_string(e.source) +
                                 ")");
      sum += d.rewards[k], size += std::abs(d.rewards[k]);
    }
    // The rewards are stored as float32, the return as the double sum of the unrounded ones.
    if (std::abs(sum - e.episode_return) > 1e-3 + 1e-6 * size)
      throw std::runtime_error(path + ": key 'episodes/return': " + row + " is " +
                               std::to_string(e.episode_return) + ", its rewards sum to " +
                               std::to_string(sum));
  }
}

// What each number of the file's episodes/status means, as EpisodeStatus's number: the file's
// metadata 'status_names' lists the names by number (every file auvnav writes; a file without
// them was numbered as EpisodeStatus, whose numbering has never changed). A file numbered
// otherwise is read by name; a name this build does not know is refused.
std::vector<std::int32_t> status_numbers(const nlohmann::json& meta, const std::string& path) {
  std::vector<std::int32_t> ours;
  if (!meta.contains("status_names")) {
    for (std::int32_t k = 0; k < missions::kEpisodeStatusCount; ++k)
      ours.push_back(k);
    return ours;
  }
  for (const std::string& name : meta.at("status_names").get<std::vector<std::string>>()) {
    const std::optional<missions::EpisodeStatus> status =
        missions::episode_status_from_string(name);
    if (!status) {
      std::string known;
      for (const std::string& n : missions::episode_status_names())
        known += (known.empty() ? "" : ", ") + n;
      throw std::runtime_error(path + ": metadata 'status_names' lists '" + name +
                               "', a status this auvnav does not know (known: " + known + ")");
    }
    ours.push_back(static_cast<std::int32_t>(*status));
  }
  return ours;
}

}  // namespace

void Dataset::append_episode(const Dataset& from, const DatasetEpisode& e) {
  if (from.layout != layout)
    throw std::invalid_argument(std::string("Dataset::append_episode: an episode of ") +
                                from.layout->name + " observations into a dataset of " +
                                layout->name);
  const auto begin = static_cast<std::size_t>(e.first), end = begin + e.steps;
  auto copy = [&](auto& to, const auto& src, std::size_t width) {
    to.insert(to.end(), src.begin() + begin * width, src.begin() + end * width);
  };
  const std::string& name = from.sources.at(static_cast<std::size_t>(e.source));
  auto it = std::find(sources.begin(), sources.end(), name);
  if (it == sources.end()) it = sources.insert(sources.end(), name);
  DatasetEpisode mine = e;
  mine.source = static_cast<std::int32_t>(it - sources.begin());
  mine.first = static_cast<std::int64_t>(size());
  copy(observations, from.observations, observation_width());
  copy(next_observations, from.next_observations, observation_width());
  copy(actions, from.actions, kActionWidth);
  copy(rewards, from.rewards, 1);
  copy(terminals, from.terminals, 1);
  copy(timeouts, from.timeouts, 1);
  episode_ids.insert(episode_ids.end(), static_cast<std::size_t>(e.steps), mine.id);
  step_sources.insert(step_sources.end(), static_cast<std::size_t>(e.steps), mine.source);
  episodes.push_back(mine);
}

Dataset group_decisions(const Dataset& data, int repeat) {
  if (repeat < 1) throw std::invalid_argument("group_decisions: repeat must be >= 1");
  if (repeat == 1) return data;
  Dataset out;
  out.sources = data.sources;
  out.metadata = data.metadata;
  out.layout = data.layout;
  out.metadata["decision_repeat"] = repeat;
  const std::size_t width = data.observation_width();
  for (const DatasetEpisode& e : data.episodes) {
    DatasetEpisode mine = e;
    mine.first = static_cast<std::int64_t>(out.size());
    mine.steps = 0;
    for (std::int64_t start = 0; start < e.steps; start += repeat) {
      const auto first = static_cast<std::size_t>(e.first + start);
      const auto count = static_cast<std::size_t>(std::min<std::int64_t>(repeat, e.steps - start));
      const std::size_t last = first + count - 1;
      const float* obs = &data.observations[first * width];
      out.observations.insert(out.observations.end(), obs, obs + width);
      const float* next = &data.next_observations[last * width];
      out.next_observations.insert(out.next_observations.end(), next, next + width);
      for (std::size_t k = 0; k < kActionWidth; ++k) {
        double sum = 0;
        for (std::size_t i = first; i <= last; ++i)
          sum += data.actions[i * kActionWidth + k];
        out.actions.push_back(static_cast<float>(sum / static_cast<double>(count)));
      }
      double reward = 0;
      for (std::size_t i = first; i <= last; ++i)
        reward += data.rewards[i];
      out.rewards.push_back(static_cast<float>(reward));
      out.terminals.push_back(data.terminals[last]);
      out.timeouts.push_back(data.timeouts[last]);
      out.episode_ids.push_back(e.id);
      out.step_sources.push_back(e.source);
      ++mine.steps;
    }
    out.episodes.push_back(mine);
  }
  return out;
}

Dataset with_collision_penalty(Dataset data, double collision_penalty) {
  const nlohmann::json reward = data.metadata.value("reward", nlohmann::json::object());
  for (const char* key : {"scale", "collision_penalty"})
    if (!reward.contains(key) || !reward.at(key).is_number())
      throw std::runtime_error(std::string("metadata 'reward' has no number '") + key +
                               "': cannot reprice failures");
  const double change = reward.at("scale").get<double>() *
                        (collision_penalty - reward.at("collision_penalty").get<double>());
  for (DatasetEpisode& e : data.episodes) {
    if (e.steps == 0 || !end_flags(static_cast<missions::EpisodeStatus>(e.status)).failed) continue;
    const auto last = static_cast<std::size_t>(e.first + e.steps - 1);
    if (!data.terminals[last])
      throw std::runtime_error("episode " + std::to_string(e.id) +
                               " failed but its last transition is not terminal");
    data.rewards[last] = static_cast<float>(data.rewards[last] + change);
    e.episode_return += change;
  }
  data.metadata["reward"]["collision_penalty"] = collision_penalty;
  return data;
}

void write_dataset(const std::string& path, const Dataset& d) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // errors become exceptions, not stderr dumps
  sim::check_replaceable(path);
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    Handle file(H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    if (!file.ok()) throw std::runtime_error(path + ": cannot create " + tmp);
    try {
      Writer w(file, path);
      Handle flag(bool_type(), H5Tclose);
      w.array("observations", H5T_NATIVE_FLOAT, d.observations, d.observation_width());
      w.array("actions", H5T_NATIVE_FLOAT, d.actions, kActionWidth);
      w.array("rewards", H5T_NATIVE_FLOAT, d.rewards);
      w.array("next_observations", H5T_NATIVE_FLOAT, d.next_observations, d.observation_width());
      w.array("terminals", flag, d.terminals);
      w.array("timeouts", flag, d.timeouts);
      w.array("infos/episode_id", H5T_NATIVE_INT64, d.episode_ids);
      w.array("infos/source", H5T_NATIVE_INT32, d.step_sources);
      std::vector<std::int64_t> id, first, steps;
      std::vector<std::int32_t> source, task, status;
      std::vector<std::uint8_t> success;
      std::vector<double> ret;
      for (const DatasetEpisode& e : d.episodes) {
        id.push_back(e.id), first.push_back(e.first), steps.push_back(e.steps);
        source.push_back(e.source), task.push_back(e.task), status.push_back(e.status);
        success.push_back(e.success), ret.push_back(e.episode_return);
      }
      w.array("episodes/id", H5T_NATIVE_INT64, id);
      w.array("episodes/source", H5T_NATIVE_INT32, source);
      w.array("episodes/task", H5T_NATIVE_INT32, task);
      w.array("episodes/status", H5T_NATIVE_INT32, status);
      w.array("episodes/success", flag, success);
      w.array("episodes/return", H5T_NATIVE_DOUBLE, ret);
      w.array("episodes/first", H5T_NATIVE_INT64, first);
      w.array("episodes/steps", H5T_NATIVE_INT64, steps);
      nlohmann::json meta = d.metadata;
      meta["sources"] = d.sources;
      meta["observation_layout"] = d.layout->name;
      meta["observation_version"] = d.layout->version;
      meta["observation_width"] = d.layout->width;
      meta["action_width"] = kActionWidth;
      meta["status_names"] = missions::episode_status_names();  // episodes/status by number
      w.text("metadata/auvnav", meta.dump());
      w.text("metadata/observation_layout", d.layout->name);
      w.text("metadata/observation_version", std::to_string(d.layout->version));
      if (H5Fflush(file, H5F_SCOPE_GLOBAL) < 0) throw std::runtime_error(path + ": flush failed");
    } catch (...) {
      std::error_code ec;
      fs::remove(tmp, ec);
      throw;
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw std::runtime_error(path + ": cannot rename the finished file into place");
  }
}

Dataset read_dataset(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  if (!fs::exists(path)) throw std::runtime_error(path + ": no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0)
    throw std::runtime_error(path + ": not an HDF5 file (expected a dataset in the D4RL layout)");
  Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.ok()) throw std::runtime_error(path + ": cannot open as HDF5");
  const Reader r(file, path);
  Dataset d;
  std::vector<std::int32_t> statuses;  // the file's status numbers as EpisodeStatus's
  const nlohmann::json meta = [&] {
    try {
      return nlohmann::json::parse(r.text("metadata/auvnav"));
    } catch (const nlohmann::json::exception& e) {
      throw std::runtime_error(path + ": key 'metadata/auvnav' is not JSON: " + e.what());
    }
  }();
  try {
    d.layout = &require_layout(meta.at("observation_layout").get<std::string>(),
                               meta.at("observation_version").get<int>(),
                               meta.at("observation_width").get<int>(), path);
    d.sources = meta.at("sources").get<std::vector<std::string>>();
    for (std::size_t i = 0; i < d.sources.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (d.sources[i] == d.sources[j])
          throw std::runtime_error(path + ": metadata/auvnav: sources " + std::to_string(j) +
                                   " and " + std::to_string(i) + " are both '" + d.sources[i] +
                                   "' (each source is named once)");
    statuses = status_numbers(meta, path);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path + ": metadata/auvnav: " + e.what());
  }
  d.metadata = meta;
  d.metadata.erase("sources");
  d.metadata["status_names"] = missions::episode_status_names();
  hsize_t n = 0, rows = 0;
  d.rewards = r.array<float>("rewards", H5T_NATIVE_FLOAT, 0, &n);
  const std::size_t width = d.observation_width();
  d.observations = r.array<float>("observations", H5T_NATIVE_FLOAT, width, &rows);
  require_rows(path, "observations", rows, n);
  d.next_observations = r.array<float>("next_observations", H5T_NATIVE_FLOAT, width, &rows);
  require_rows(path, "next_observations", rows, n);
  d.actions = r.array<float>("actions", H5T_NATIVE_FLOAT, kActionWidth, &rows);
  require_rows(path, "actions", rows, n);
  d.terminals = r.flags("terminals", &rows);
  require_rows(path, "terminals", rows, n);
  d.timeouts = r.flags("timeouts", &rows);
  require_rows(path, "timeouts", rows, n);
  d.episode_ids = r.array<std::int64_t>("infos/episode_id", H5T_NATIVE_INT64, 0, &rows);
  require_rows(path, "infos/episode_id", rows, n);
  d.step_sources = r.array<std::int32_t>("infos/source", H5T_NATIVE_INT32, 0, &rows);
  require_rows(path, "infos/source", rows, n);
  require_finite(path, "rewards", d.rewards, 1);
  require_finite(path, "observations", d.observations, width);
  require_finite(path, "next_observations", d.next_observations, width);
  require_finite(path, "actions", d.actions, kActionWidth);
  for (std::size_t i = 0; i < d.actions.size(); ++i)
    if (std::abs(d.actions[i]) > 1.0f + 1e-6f)
      throw std::runtime_error(path + ": key 'actions' row " + std::to_string(i / kActionWidth) +
                               " is outside [-1, 1]");
  hsize_t e = 0;
  const auto id = r.array<std::int64_t>("episodes/id", H5T_NATIVE_INT64, 0, &e);
  const auto source = r.array<std::int32_t>("episodes/source", H5T_NATIVE_INT32, 0, &rows);
  require_rows(path, "episodes/source", rows, e);
  const auto task = r.array<std::int32_t>("episodes/task", H5T_NATIVE_INT32, 0, &rows);
  require_rows(path, "episodes/task", rows, e);
  const auto status = r.array<std::int32_t>("episodes/status", H5T_NATIVE_INT32, 0, &rows);
  require_rows(path, "episodes/status", rows, e);
  const auto success = r.flags("episodes/success", &rows);
  require_rows(path, "episodes/success", rows, e);
  const auto ret = r.array<double>("episodes/return", H5T_NATIVE_DOUBLE, 0, &rows);
  require_rows(path, "episodes/return", rows, e);
  const auto first = r.array<std::int64_t>("episodes/first", H5T_NATIVE_INT64, 0, &rows);
  require_rows(path, "episodes/first", rows, e);
  const auto steps = r.array<std::int64_t>("episodes/steps", H5T_NATIVE_INT64, 0, &rows);
  require_rows(path, "episodes/steps", rows, e);
  std::int64_t next_row = 0;
  for (std::size_t i = 0; i < id.size(); ++i) {
    if (first[i] != next_row || steps[i] < 1)
      throw std::runtime_error(path + ": episodes row " + std::to_string(i) +
                               " does not continue the transitions (first " +
                               std::to_string(first[i]) + ", expected " + std::to_string(next_row) +
                               ")");
    if (source[i] < 0 || source[i] >= static_cast<std::int32_t>(d.sources.size()))
      throw std::runtime_error(path + ": key 'episodes/source' row " + std::to_string(i) + " is " +
                               std::to_string(source[i]) + ", expected a source index 0 to " +
                               std::to_string(d.sources.size() - 1) + " (metadata 'sources')");
    if (status[i] < 0 || status[i] >= static_cast<std::int32_t>(statuses.size()))
      throw std::runtime_error(path + ": key 'episodes/status' row " + std::to_string(i) + " is " +
                               std::to_string(status[i]) + ", expected a status number 0 to " +
                               std::to_string(statuses.size() - 1) + " (metadata 'status_names')");
    next_row += steps[i];
    d.episodes.push_back({id[i], source[i], task[i], statuses[static_cast<std::size_t>(status[i])],
                          success[i] != 0, ret[i], first[i], steps[i]});
  }
  if (next_row != static_cast<std::int64_t>(n))
    throw std::runtime_error(path + ": the episodes cover " + std::to_string(next_row) +
                             " transitions of " + std::to_string(n));
  require_rows_match_episodes(path, d);
  return d;
}

std::vector<SourceSummary> summarize_dataset(const Dataset& d) {
  std::vector<SourceSummary> out(d.sources.size());
  for (std::size_t i = 0; i < d.sources.size(); ++i)
    out[i].source = d.sources[i];
  for (const DatasetEpisode& e : d.episodes) {
    SourceSummary& s = out.at(static_cast<std::size_t>(e.source));
    ++s.episodes, s.steps += e.steps, s.successes += e.success;
    s.mean_return += e.episode_return;
  }
  for (SourceSummary& s : out)
    if (s.episodes) s.mean_return /= static_cast<double>(s.episodes);
  return out;
}

}  // namespace auvnav::learning
