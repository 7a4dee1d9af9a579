#include "controllers_command.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <auvnav/sim/data_files.hpp>

#include "all_controllers.hpp"

namespace auvnav::apps {
namespace {

namespace fs = std::filesystem;

constexpr int kNameWidth = 16;
constexpr std::size_t kTextWidth = 100;

// `text` in lines of at most kTextWidth characters, each after the name column.
void print_wrapped(const std::string& name, const std::string& text) {
  std::istringstream words(text);
  std::string word, line;
  bool first = true;
  const auto flush = [&] {
    std::printf("  %-*s %s\n", kNameWidth, first ? name.c_str() : "", line.c_str());
    first = false;
    line.clear();
  };
  while (words >> word) {
    if (!line.empty() && line.size() + 1 + word.size() > kTextWidth) flush();
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty() || first) flush();
}

// models/figures.csv as found among the model folders' places: controller -> its figures, one
// line each ("dynamic100.yaml, 100 tasks: 93 % [86, 97] at 0ab670f").
std::map<std::string, std::vector<std::string>> shipped_figures() {
  std::map<std::string, std::vector<std::string>> figures;
  for (const fs::path& file : sim::model_candidates("models/figures.csv")) {
    std::ifstream in(file);
    if (!in) continue;
    std::string row;
    std::getline(in, row);  // header: controller,suite,tasks,success,ci_low,ci_high,commit
    while (std::getline(in, row)) {
      std::vector<std::string> f;
      std::stringstream cells(row);
      for (std::string c; std::getline(cells, c, ',');)
        f.push_back(c);
      if (f.size() != 7) continue;
      std::string line = f[1] + ", " + f[2] + ": " + f[3] + " %";
      if (!f[4].empty()) line += " [" + f[4] + ", " + f[5] + "]";
      figures[f[0]].push_back(line + " at " + f[6]);
    }
    break;
  }
  return figures;
}

// Where the policy's folder is found (sim::model_candidates' order), or that it is not.
std::string model_folder(const learning::ShippedPolicy& s) {
  const std::string name = std::string("models/") + s.folder;
  for (const fs::path& p : sim::model_candidates(name))
    if (fs::exists(p / "actor.json")) return p.string();
  return "not found (" + name + "; set AUVNAV_MODELS to the models folder)";
}

}  // namespace

void add_controllers_command(CLI::App& app, ControllersOptions& o) {
  auto* c = app.add_subcommand(
      "controllers",
      "List the controllers that can fly: name, what it is, for the shipped policies the model "
      "folder and its figures");
  c->add_option("--plugin", o.plugins, "Shared library registering more controllers (repeatable)");
}

int run_controllers_command(const ControllersOptions& o) {
  const controllers::Registry registry = all_controllers(o.plugins);
  std::map<std::string, const learning::ShippedPolicy*> shipped;
  for (const learning::ShippedPolicy& s : learning::shipped_policies())
    shipped[s.name] = &s;
  const auto figures = shipped_figures();
  std::printf(
      "Controllers (fly one with --controller NAME or NAME:key=value:..., "
      "docs/controllers.md):\n");
  for (const std::string& name : registry.names()) {
    print_wrapped(name, registry.description(name));
    const auto s = shipped.find(name);
    if (s != shipped.end()) print_wrapped("", "model: " + model_folder(*s->second));
    const auto f = figures.find(name);
    if (f != figures.end())
      for (const std::string& line : f->second)
        print_wrapped("", line);
  }
  return 0;
}

}  // namespace auvnav::apps
