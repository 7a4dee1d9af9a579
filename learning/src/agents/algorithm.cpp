#include <auvnav/learning/agents/algorithm.hpp>
#include <auvnav/learning/agents/behaviour_cloning.hpp>
#include <auvnav/learning/agents/cql.hpp>
#include <auvnav/learning/agents/iql.hpp>

namespace auvnav::learning {

const std::vector<std::string>& offline_algorithm_names() {
  static const std::vector<std::string> names = {"cql", "iql", "bc"};
  return names;
}

std::unique_ptr<Algorithm> make_offline_algorithm(const std::string& name, const SacConfig& config,
                                                  const OfflineSettings& settings,
                                                  std::uint64_t seed, int heads) {
  if (name == "cql") return std::make_unique<Cql>(config, settings.cql, seed, heads);
  if (heads != 1)
    throw std::invalid_argument("heads: an actor of several heads is trained by cql only, not " +
                                name);
  if (name == "iql") return std::make_unique<Iql>(config, settings.iql, seed);
  if (name == "bc") return std::make_unique<BehaviourCloning>(config, seed);
  throw std::invalid_argument("algorithm: '" + name + "' is not an offline algorithm (expected " +
                              "cql, iql or bc)");
}

}  // namespace auvnav::learning
