// Datasets merged: the shards of one collection back into it, or several collections side by
// side (learning/include/auvnav/learning/data/dataset.hpp).
#include <algorithm>
#include <map>
#include <stdexcept>

#include <auvnav/learning/data/dataset.hpp>

namespace auvnav::learning {

namespace {

// A controller that both collections flew over the same suite and seed (their common tasks are
// the same flights), or "" when none did. Files without a suite (assembled by hand) share none.
std::string shared_flights(const Dataset& a, const Dataset& b) {
  const nlohmann::json &ma = a.metadata, &mb = b.metadata;
  if (!ma.contains("suite") || ma.value("suite", "") != mb.value("suite", "") ||
      ma.value("seed", nlohmann::json()) != mb.value("seed", nlohmann::json()))
    return "";
  for (const auto& c : ma.value("controllers", nlohmann::json::array()))
    for (const auto& d : mb.value("controllers", nlohmann::json::array()))
      if (c == d) return c.get<std::string>();
  return "";
}

}  // namespace

Dataset merge_datasets(const std::vector<Dataset>& parts, const std::vector<std::string>& names) {
  if (parts.empty()) throw std::runtime_error("merge: no datasets given");
  if (names.size() != parts.size())
    throw std::invalid_argument("merge_datasets: one name per dataset expected");
  auto collection = [](const Dataset& d) {
    const nlohmann::json& m = d.metadata;
    return nlohmann::json{{"suite", m.value("suite", "")},
                          {"seed", m.value("seed", nlohmann::json())},
                          {"controllers", m.value("controllers", nlohmann::json())},
                          {"episodes", m.value("episodes", nlohmann::json())},
                          {"reward", m.value("reward", nlohmann::json())}};
  };
  bool shards = true;
  for (const Dataset& d : parts) {
    shards = shards && collection(d) == collection(parts.front()) && d.metadata.contains("shard");
    if (d.metadata.value("reward", nlohmann::json()) !=
        parts.front().metadata.value("reward", nlohmann::json()))
      throw std::runtime_error("merge: " + names[static_cast<std::size_t>(&d - parts.data())] +
                               " was collected with other reward constants than " + names.front());
    if (d.layout != parts.front().layout)
      throw std::runtime_error("merge: " + names[static_cast<std::size_t>(&d - parts.data())] +
                               " holds " + d.layout->name + " observations, " + names.front() +
                               " " + parts.front().layout->name);
  }
  Dataset out;
  out.metadata = parts.front().metadata;
  out.layout = parts.front().layout;
  out.metadata.erase("shard");
  out.metadata["merged_from"] = names;
  if (shards) {
    std::map<std::int64_t, std::pair<const Dataset*, const DatasetEpisode*>> by_id;
    for (std::size_t p = 0; p < parts.size(); ++p)
      for (const DatasetEpisode& e : parts[p].episodes)
        if (!by_id.emplace(e.id, std::make_pair(&parts[p], &e)).second)
          throw std::runtime_error("merge: episode " + std::to_string(e.id) + " is in " + names[p] +
                                   " and in an earlier file (the same shard twice?)");
    // Every shard of the collection once, or the merge is not the collection.
    const int count = parts.front().metadata.at("shard").at(1).get<int>();
    std::vector<int> seen(static_cast<std::size_t>(count), 0);
    nlohmann::json skipped = nlohmann::json::array();  // {task, controller}, as collect lists them
    for (const Dataset& d : parts) {
      const nlohmann::json& shard = d.metadata.at("shard");
      if (shard.at(1).get<int>() != count)
        throw std::runtime_error("merge: " + names[static_cast<std::size_t>(&d - parts.data())] +
                                 " is a shard of " + shard.at(1).dump() + ", " + names.front() +
                                 " of " + std::to_string(count));
      ++seen.at(shard.at(0).get<std::size_t>());
      for (const auto& e : d.metadata.value("skipped_episodes", nlohmann::json::array()))
        skipped.push_back(e);
    }
    for (int k = 0; k < count; ++k)
      if (seen[static_cast<std::size_t>(k)] != 1)
        throw std::runtime_error("merge: shard " + std::to_string(k) + "/" + std::to_string(count) +
                                 " is given " + std::to_string(seen[static_cast<std::size_t>(k)]) +
                                 " times (each shard exactly once)");
    // Sources in the collection's order, as an unsharded run lists them.
    out.sources = parts.front().metadata.value("controllers", std::vector<std::string>());
    const auto order = [&](const nlohmann::json& e) {
      const auto name = e.at("controller").get<std::string>();
      return std::make_pair(
          e.at("task").get<int>(),
          std::find(out.sources.begin(), out.sources.end(), name) - out.sources.begin());
    };
    std::sort(skipped.begin(), skipped.end(),
              [&](const auto& a, const auto& b) { return order(a) < order(b); });
    out.metadata["skipped_episodes"] = skipped;
    for (const auto& [id, where] : by_id)
      out.append_episode(*where.first, *where.second);
    return out;
  }
  // Collections are deterministic: two files of the same suite and seed that share a controller
  // (a copy, one file given twice, or a longer run of the same collection) hold the same flights
  // of their common tasks, which would count twice.
  for (std::size_t p = 0; p < parts.size(); ++p)
    for (std::size_t q = 0; q < p; ++q)
      if (const std::string shared = shared_flights(parts[p], parts[q]); !shared.empty())
        throw std::runtime_error("merge: " + names[p] + " and " + names[q] +
                                 " fly the same tasks of the same suite and seed with " + shared +
                                 ": those flights would count twice; collect another seed or "
                                 "other controllers");
  std::int64_t offset = 0;
  nlohmann::json collections = nlohmann::json::array();
  for (const Dataset& d : parts) {
    std::int64_t top = -1;
    for (DatasetEpisode e : d.episodes) {
      top = std::max(top, e.id);
      e.id += offset;
      out.append_episode(d, e);
    }
    offset += top + 1;
    collections.push_back(collection(d));
  }
  out.metadata["collections"] = collections;
  return out;
}

}  // namespace auvnav::learning
