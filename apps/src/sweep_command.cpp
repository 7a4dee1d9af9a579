#include "sweep_command.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <auvnav/learning/training/offline.hpp>
#include <auvnav/learning/training/online.hpp>
#include <auvnav/sim/files.hpp>

namespace auvnav::apps {

namespace fs = std::filesystem;

void add_sweep_command(CLI::App& app, SweepOptions& o) {
  auto* s = app.add_subcommand("sweep",
                               "Train several seeds or settings of SAC or CQL (one per MPI rank) "
                               "and gather their evaluations in one table");
  s->add_option("config", o.config, "Sweep file (YAML, docs/cluster.md)")->required();
  s->add_option("--out", o.out, "Folder for the runs and the table")->capture_default_str();
  s->add_flag("--resume", o.resume,
              "Keep finished runs; continue unfinished ones from their newest checkpoint");
}

namespace {

struct SweepRun {
  std::string name;     // <variant>-seed<k>
  std::string variant;  // its name in the sweep file
  long long seed = 0;
  YAML::Node config;  // the training config of this run
};

struct Sweep {
  std::string algorithm;  // sac | cql
  std::string dataset;    // cql only
  std::vector<SweepRun> runs;
};

[[noreturn]] void fail(const std::string& file, const YAML::Node& at, const std::string& what) {
  throw std::runtime_error(file + ":" + std::to_string(at.Mark().line + 1) + ": " + what);
}

// Paths in a training config are relative to its folder; the run's copy lives elsewhere.
void make_paths_absolute(YAML::Node config, const fs::path& base) {
  const auto fix = [&](YAML::Node holder) {
    if (holder && holder.IsMap() && holder["suite"])
      holder["suite"] =
          fs::absolute(base / holder["suite"].as<std::string>()).lexically_normal().string();
  };
  fix(config);
  fix(config["validation"]);
  if (config["base"])
    config["base"] =
        fs::absolute(base / config["base"].as<std::string>()).lexically_normal().string();
  if (config["curriculum"])
    for (YAML::Node stage : config["curriculum"])
      fix(stage);
}

std::vector<std::string> dotted_parts(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream in(key);
  for (std::string p; std::getline(in, p, '.');)
    parts.push_back(p);
  return parts;
}

// `set: {sac.actor_lr: 3e-4}`: a dotted key names a nested one of the training config.
void set_dotted(YAML::Node config, const std::string& key, const YAML::Node& value) {
  const std::vector<std::string> parts = dotted_parts(key);
  std::vector<YAML::Node> path{config};
  for (std::size_t i = 0; i + 1 < parts.size(); ++i)
    path.push_back(path.back()[parts[i]]);
  path.back()[parts.back()] = YAML::Clone(value);
}

// The value a variant sets, its paths (a suite, a base) made absolute from `base`, the sweep
// file's folder: the variant's paths are the sweep file's, as the config's own are the config's.
YAML::Node with_absolute_paths(const std::string& key, const YAML::Node& value,
                               const fs::path& base) {
  YAML::Node partial(YAML::NodeType::Map);  // a Node copied before it holds anything shares nothing
  set_dotted(partial, key, value);
  make_paths_absolute(partial, base);
  YAML::Node at = partial;
  for (const std::string& part : dotted_parts(key))
    at.reset(at[part]);
  return at;
}

// A variant's `set` keys, each of which must be one the run keeps: not `seed` (the sweep gives
// every run its seed from `seeds:`, over whatever a variant sets), not a key twice or a key and a
// key inside it (`sac` and `sac.actor_lr`: the later would replace the earlier), no empty part.
void check_set_keys(const std::string& file, const std::string& variant, const YAML::Node& set) {
  std::vector<std::pair<std::string, YAML::Node>> seen;
  for (const auto& kv : set) {
    const std::string key = kv.first.Scalar();
    const std::string at = "variants: '" + variant + "': set: " + key + ": ";
    if (key.empty() || key.front() == '.' || key.back() == '.' ||
        key.find("..") != std::string::npos)
      fail(file, kv.first, at + "expected a key of the training config (dotted: sac.actor_lr)");
    if (key == "seed" || key.rfind("seed.", 0) == 0)
      fail(file, kv.first,
           at + "the sweep gives each run its seed from seeds:, which would replace this one "
                "(list the seeds in seeds: instead)");
    for (const auto& [other, node] : seen) {
      const auto inside = [](const std::string& a, const std::string& b) {
        return a.size() > b.size() && a.compare(0, b.size(), b) == 0 && a[b.size()] == '.';
      };
      if (key == other || inside(key, other) || inside(other, key))
        fail(file, kv.first,
             at + "also set as " + other + " on line " + std::to_string(node.Mark().line + 1) +
                 " (expected each setting once: the later would replace the earlier)");
    }
    seen.emplace_back(key, kv.first);
  }
}

Sweep load_sweep(const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::BadFile&) {
    throw std::runtime_error(file + ": cannot open the sweep file");
  } catch (const YAML::ParserException& e) {
    throw std::runtime_error(file + ":" + std::to_string(e.mark.line + 1) +
                             ": not valid YAML: " + e.msg);
  }
  if (!root.IsMap()) throw std::runtime_error(file + ": expected a map of sweep settings");
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key != "algorithm" && key != "config" && key != "dataset" && key != "seeds" &&
        key != "variants")
      fail(file, kv.first,
           "unknown key '" + key + "' (expected algorithm, config, dataset, seeds, variants)");
  }
  const fs::path base = fs::path(file).parent_path();
  Sweep s;
  if (!root["algorithm"])
    throw std::runtime_error(file + ": algorithm: missing (sac, cql, iql or bc)");
  s.algorithm = root["algorithm"].as<std::string>();
  const bool offline = s.algorithm == "cql" || s.algorithm == "iql" || s.algorithm == "bc";
  if (s.algorithm != "sac" && !offline)
    fail(file, root["algorithm"],
         "algorithm: '" + s.algorithm + "' (expected sac, cql, iql or bc)");
  if (!root["config"]) throw std::runtime_error(file + ": config: missing (a training config)");
  const fs::path config_path = base / root["config"].as<std::string>();
  if (offline) {
    if (!root["dataset"])
      throw std::runtime_error(file + ": dataset: missing (" + s.algorithm + " learns from one)");
    s.dataset = fs::absolute(base / root["dataset"].as<std::string>()).lexically_normal().string();
  } else if (root["dataset"]) {
    fail(file, root["dataset"], "dataset: only for the offline algorithms (cql, iql, bc)");
  }
  YAML::Node seeds = root["seeds"];
  if (!seeds || !seeds.IsSequence() || seeds.size() == 0)
    throw std::runtime_error(file + ": seeds: expected a list of seeds, e.g. [1, 2, 3]");
  for (std::size_t i = 0; i < seeds.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (seeds[i].Scalar() == seeds[j].Scalar())
        fail(file, seeds[i], "seeds: " + seeds[i].Scalar() + " given twice (expected each once)");
  YAML::Node variants = root["variants"];
  if (!variants) variants.push_back(YAML::Load("{name: base}"));
  if (!variants.IsSequence()) fail(file, variants, "variants: expected a list of {name, set}");
  for (const YAML::Node& v : variants) {
    if (!v.IsMap() || !v["name"]) fail(file, v, "variants: each needs a name");
    const std::string variant = v["name"].as<std::string>();
    if (variant.empty() || variant.find_first_of("/ ") != std::string::npos)
      fail(file, v["name"], "variants: name '" + variant + "' (a folder name: no / or spaces)");
    for (const YAML::Node& seed_node : seeds) {
      SweepRun r;
      r.variant = variant;
      try {
        r.seed = seed_node.as<long long>();
      } catch (const YAML::Exception&) {
        fail(file, seed_node, "seeds: '" + seed_node.Scalar() + "' is not an integer");
      }
      r.name = variant + "-seed" + std::to_string(r.seed);
      for (const SweepRun& other : s.runs)
        if (other.name == r.name) fail(file, v, "variants: '" + variant + "' twice");
      try {
        r.config = YAML::LoadFile(config_path.string());
      } catch (const YAML::Exception& e) {
        throw std::runtime_error(file + ": config: " + config_path.string() + ": " + e.what());
      }
      make_paths_absolute(r.config, config_path.parent_path());
      if (v["set"]) {
        if (!v["set"].IsMap()) fail(file, v["set"], "set: expected {key: value, ...}");
        check_set_keys(file, variant, v["set"]);
        for (const auto& kv : v["set"]) {
          const std::string key = kv.first.as<std::string>();
          set_dotted(r.config, key, with_absolute_paths(key, kv.second, base));
        }
      }
      r.config["seed"] = r.seed;
      s.runs.push_back(r);
    }
  }
  return s;
}

fs::path run_dir(const SweepOptions& o, const SweepRun& r) {
  return fs::path(o.out) / r.name;
}

// Writes the run's config and checks it as train-sac / train-cql would, before anything trains.
std::string write_and_check_config(const SweepOptions& o, const Sweep& s, const SweepRun& r,
                                   bool write) {
  const fs::path dir = run_dir(o, r);
  const std::string path = (dir / "config.yaml").string();
  YAML::Emitter out;
  out << r.config;
  if (write) {
    fs::create_directories(dir);
    sim::write_file_atomically(path, std::string("# written by auvnav sweep ") + o.config +
                                         " (variant " + r.variant + ")\n" + out.c_str() + "\n");
  }
  // The loaders read files: check a copy of the text (paths in it are absolute), so that every
  // rank can check every run before any of them trains.
  const fs::path check =
      fs::temp_directory_path() / ("auvnav_sweep_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(check) << out.c_str() << "\n";
  try {
    if (s.algorithm == "sac")
      learning::load_train_sac_config(check.string());
    else
      learning::load_train_offline_config(check.string(), s.algorithm);
    fs::remove(check);
  } catch (const std::exception& e) {
    fs::remove(check);
    throw std::runtime_error(o.config + ": variant '" + r.variant + "' (" + r.name +
                             "): " + e.what());
  }
  return path;
}

nlohmann::json train_run(const SweepOptions& o, const Sweep& s, const SweepRun& r, bool resume,
                         const std::string& command_line) {
  const std::string config = write_and_check_config(o, s, r, true);
  const std::string out = (run_dir(o, r) / "train").string();
  learning::TrainResult t;
  const learning::Start start =
      resume ? learning::Start::kFromCheckpoint : learning::Start::kAfresh;
  if (s.algorithm == "sac")
    t = learning::train_sac(learning::load_train_sac_config(config), out, start, command_line);
  else
    t = learning::train_offline(learning::load_train_offline_config(config, s.algorithm), s.dataset,
                                out, start, command_line);
  if (t.interrupted) throw std::runtime_error(r.name + ": interrupted (checkpoint saved)");
  return {{"run", r.name},
          {"variant", r.variant},
          {"seed", r.seed},
          {"algorithm", s.algorithm},
          {"env_steps", t.env_steps},
          {"updates", t.updates},
          {"wall_seconds", t.wall_seconds},
          {"validation_success", t.validation_success},
          {"validation_collision", t.validation_collision},
          {"policy", out + "/policy"}};
}

// One row per run, then mean and spread per variant: what a sweep is read for.
void write_table(const SweepOptions& o, const Sweep& s) {
  std::string csv =
      "run,variant,seed,env_steps,updates,wall_s,validation_success,"
      "validation_collision\n";
  std::printf("%-24s %6s %10s %9s %9s %9s\n", "run", "seed", "updates", "wall(s)", "success",
              "collide");
  std::map<std::string, std::vector<double>> by_variant;
  std::vector<std::string> order;
  for (const SweepRun& r : s.runs) {
    std::ifstream in(run_dir(o, r) / "result.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    char row[320];
    std::snprintf(row, sizeof row, "%s,%s,%lld,%ld,%ld,%.1f,%.4f,%.4f\n", r.name.c_str(),
                  r.variant.c_str(), r.seed, j.at("env_steps").get<long>(),
                  j.at("updates").get<long>(), j.at("wall_seconds").get<double>(),
                  j.at("validation_success").get<double>(),
                  j.at("validation_collision").get<double>());
    csv += row;
    std::printf("%-24s %6lld %10ld %9.0f %8.1f%% %8.1f%%\n", r.name.c_str(), r.seed,
                j.at("updates").get<long>(), j.at("wall_seconds").get<double>(),
                100 * j.at("validation_success").get<double>(),
                100 * j.at("validation_collision").get<double>());
    if (!by_variant.count(r.variant)) order.push_back(r.variant);
    by_variant[r.variant].push_back(j.at("validation_success").get<double>());
  }
  std::string summary = "variant,runs,success_mean,success_std,success_min,success_max\n";
  std::printf("%-24s %6s %9s %9s %9s %9s\n", "variant", "runs", "mean", "std", "min", "max");
  for (const std::string& v : order) {
    const std::vector<double>& x = by_variant[v];
    double mean = 0, var = 0;
    for (double a : x)
      mean += a / static_cast<double>(x.size());
    for (double a : x)
      var += (a - mean) * (a - mean) / static_cast<double>(std::max<std::size_t>(1, x.size() - 1));
    const double lo = *std::min_element(x.begin(), x.end());
    const double hi = *std::max_element(x.begin(), x.end());
    char row[256];
    std::snprintf(row, sizeof row, "%s,%zu,%.4f,%.4f,%.4f,%.4f\n", v.c_str(), x.size(), mean,
                  std::sqrt(var), lo, hi);
    summary += row;
    std::printf("%-24s %6zu %8.1f%% %8.1f%% %8.1f%% %8.1f%%\n", v.c_str(), x.size(), 100 * mean,
                100 * std::sqrt(var), 100 * lo, 100 * hi);
  }
  sim::write_file_atomically(fs::path(o.out) / "sweep.csv", csv);
  sim::write_file_atomically(fs::path(o.out) / "summary.csv", summary);
  std::printf(
      "wrote %s/sweep.csv and summary.csv (validation success of each run's last "
      "evaluation)\n",
      o.out.c_str());
}

}  // namespace

int run_sweep_command(const SweepOptions& o, const std::string& command_line,
                      const ProcessGroup& group) {
  const Sweep s = load_sweep(o.config);
  for (const SweepRun& r : s.runs)
    write_and_check_config(o, s, r, false);  // every rank: a bad variant fails before training
  if (group.rank() == 0)
    std::printf("sweep %s: %zu runs of %s on %d rank(s)\n", o.config.c_str(), s.runs.size(),
                s.algorithm.c_str(), group.size());
  std::fflush(stdout);
  const int n = static_cast<int>(s.runs.size());
  const auto result_path = [&](int k) {
    return run_dir(o, s.runs[static_cast<std::size_t>(k)]) / "result.json";
  };
  const bool complete = run_parts(
      group, n, o.resume, [&](int k) { return fs::exists(result_path(k)); },
      [&](int k) {
        const SweepRun& r = s.runs[static_cast<std::size_t>(k)];
        std::printf("[rank %d] training %s\n", group.rank(), r.name.c_str());
        std::fflush(stdout);
        const nlohmann::json result = train_run(o, s, r, o.resume, command_line);
        sim::write_file_atomically(result_path(k), result.dump(1) + "\n");
        std::printf("[rank %d] %s: validation success %.1f %% after %.0f s\n", group.rank(),
                    r.name.c_str(), 100 * result.at("validation_success").get<double>(),
                    result.at("wall_seconds").get<double>());
        std::fflush(stdout);
      },
      "sweep", o.out);
  if (!complete) return 1;
  if (group.rank() == 0) write_table(o, s);
  return 0;
}

}  // namespace auvnav::apps
