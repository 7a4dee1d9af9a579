#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <dlfcn.h>
#include <elf.h>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <auvnav/controllers/action_noise.hpp>
#include <auvnav/controllers/registry.hpp>

namespace auvnav::controllers {

void Registry::add(const std::string& name, const std::string& description, Factory factory) {
  if (name.empty()) throw std::invalid_argument("Registry::add: a controller needs a name");
  if (entries_.count(name)) {
    throw std::invalid_argument("Registry::add: a controller named '" + name +
                                "' is registered already");
  }
  entries_[name] = {description, std::move(factory)};
}

std::vector<std::string> Registry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, entry] : entries_)
    out.push_back(name);
  return out;
}

const std::string& Registry::description(const std::string& name) const {
  return entries_.at(name).description;
}

namespace {
// The registries whose create() is running on this thread, innermost last.
thread_local std::vector<const Registry*> g_creating;
}  // namespace

const Registry& Registry::creating() {
  if (g_creating.empty())
    throw std::logic_error("Registry::creating: called outside a factory run by Registry::create");
  return *g_creating.back();
}

std::unique_ptr<Controller> Registry::create(const std::string& name, Parameters params) const {
  const auto it = entries_.find(name);
  if (it == entries_.end()) {
    std::string known;
    for (const auto& [n, e] : entries_)
      known += (known.empty() ? "" : ", ") + n;
    throw ConfigError("unknown controller '" + name + "' (known: " + known + ")");
  }
  params.set_owner("controller " + name);
  struct Creating {
    explicit Creating(const Registry* r) { g_creating.push_back(r); }
    ~Creating() { g_creating.pop_back(); }
  } creating(this);
  const ActionNoise noise = ActionNoise::from(params);
  std::unique_ptr<Controller> controller;
  try {
    controller = it->second.factory(params);
  } catch (const std::exception&) {
    throw;
  } catch (...) {
    throw ConfigError("controller " + name +
                      ": its factory threw something that is not a std::exception");
  }
  if (!controller)
    throw ConfigError("controller " + name + ": its factory returned no controller (nullptr)");
  params.require_all_used();
  return with_action_noise(std::move(controller), noise);
}

namespace {

// The shortest text that reads back as `x` ("0.3", not "0.29999999999999999").
std::string shortest(double x) {
  for (int digits = 6;; ++digits) {
    std::ostringstream s;
    s.precision(digits);
    s << x;
    if (digits >= 17 || std::strtod(s.str().c_str(), nullptr) == x) return s.str();
  }
}

}  // namespace

std::string format_controller_spec(const ControllerSpec& spec) {
  std::ostringstream out;
  out << spec.name;
  for (const auto& [key, value] : spec.parameters.values()) {
    out << ':' << key << '=';
    if (const auto* b = std::get_if<bool>(&value)) out << (*b ? "true" : "false");
    if (const auto* d = std::get_if<double>(&value)) out << shortest(*d);
    if (const auto* t = std::get_if<std::string>(&value)) out << *t;
    if (const auto* l = std::get_if<std::vector<double>>(&value)) {
      out << '[';
      for (std::size_t i = 0; i < l->size(); ++i)
        out << (i ? "," : "") << shortest((*l)[i]);
      out << ']';
    }
  }
  return out.str();
}

ControllerSpec parse_controller_spec(const std::string& spec) {
  ControllerSpec out;
  std::map<std::string, ParameterValue> values;
  std::size_t begin = 0;
  for (bool first = true;; first = false) {
    const std::size_t end = spec.find(':', begin);
    const std::string part = spec.substr(begin, end == std::string::npos ? end : end - begin);
    if (first) {
      out.name = part;
    } else {
      const std::size_t eq = part.find('=');
      if (eq == 0 || eq == std::string::npos || eq + 1 == part.size())
        throw ConfigError("controller '" + spec + "': '" + part +
                          "' is not key=value (expected name:key=value:key=value)");
      const std::string key = part.substr(0, eq), text = part.substr(eq + 1);
      if (values.count(key)) throw ConfigError("controller '" + spec + "': '" + key + "' twice");
      char* rest = nullptr;
      const double number = std::strtod(text.c_str(), &rest);
      if (text == "true" || text == "false")
        values[key] = text == "true";
      else if (rest && *rest == '\0')
        values[key] = number;
      else
        values[key] = text;
    }
    if (end == std::string::npos) break;
    begin = end + 1;
  }
  if (out.name.empty()) throw ConfigError("controller '" + spec + "': no controller name");
  out.parameters = Parameters(std::move(values));
  return out;
}

std::unique_ptr<Controller> Registry::create_from_spec(const std::string& spec) const {
  ControllerSpec s = parse_controller_spec(spec);
  return create(s.name, std::move(s.parameters));
}

namespace {

// dlopen maps a shared library cut short and dies of SIGBUS touching the missing pages: check
// that every segment it would map, and the section table, lie within the file.
void check_library_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;  // dlopen names why
  in.seekg(0, std::ios::end);
  const auto size = static_cast<std::uint64_t>(in.tellg());
  in.seekg(0);
  Elf64_Ehdr h{};
  if (!in.read(reinterpret_cast<char*>(&h), sizeof h) ||
      std::memcmp(h.e_ident, ELFMAG, SELFMAG) != 0 || h.e_ident[EI_CLASS] != ELFCLASS64)
    return;  // not a 64-bit ELF file: dlopen refuses it by itself
  const auto cut = [&](std::uint64_t offset, std::uint64_t length) {
    return offset > size || length > size - offset;
  };
  bool short_file = cut(h.e_phoff, std::uint64_t(h.e_phnum) * h.e_phentsize) ||
                    cut(h.e_shoff, std::uint64_t(h.e_shnum) * h.e_shentsize);
  for (int i = 0; !short_file && i < h.e_phnum && h.e_phentsize == sizeof(Elf64_Phdr); ++i) {
    Elf64_Phdr ph{};
    in.seekg(static_cast<std::streamoff>(h.e_phoff + std::uint64_t(i) * sizeof ph));
    if (!in.read(reinterpret_cast<char*>(&ph), sizeof ph))
      short_file = true;
    else if (ph.p_type == PT_LOAD && cut(ph.p_offset, ph.p_filesz))
      short_file = true;
  }
  if (short_file)
    throw std::runtime_error("plugin " + path + ": the library file is cut short (" +
                             std::to_string(size) + " bytes); rebuild or copy it again");
}

}  // namespace

std::vector<std::string> Registry::load_plugin(const std::string& path) {
  check_library_file(path);
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) throw std::runtime_error("plugin " + path + ": cannot be loaded: " + ::dlerror());
  std::shared_ptr<void> library(handle, [](void* h) { ::dlclose(h); });
  using VersionFn = int (*)();
  using RegisterFn = void (*)(Registry*);
  auto version = reinterpret_cast<VersionFn>(::dlsym(handle, "auvnav_plugin_interface_version"));
  auto reg = reinterpret_cast<RegisterFn>(::dlsym(handle, "auvnav_plugin_register"));
  if (!version || !reg) {
    throw std::runtime_error("plugin " + path +
                             ": not an auvnav controller plugin (it does not export "
                             "auvnav_plugin_interface_version and auvnav_plugin_register; use "
                             "AUVNAV_CONTROLLER_PLUGIN)");
  }
  if (version() != AUVNAV_CONTROLLER_INTERFACE_VERSION) {
    throw std::runtime_error("plugin " + path + ": built against controller interface version " +
                             std::to_string(version()) + ", this auvnav has version " +
                             std::to_string(AUVNAV_CONTROLLER_INTERFACE_VERSION) +
                             ": rebuild it against this installation");
  }
  const std::vector<std::string> before = names();
  try {
    reg(this);
  } catch (const std::exception& e) {
    throw std::runtime_error("plugin " + path + ": its registration failed: " + e.what());
  } catch (...) {
    throw std::runtime_error("plugin " + path +
                             ": its registration threw something that is not a std::exception");
  }
  libraries_.push_back(library);
  std::vector<std::string> added;
  for (const std::string& n : names()) {
    if (std::find(before.begin(), before.end(), n) == before.end()) added.push_back(n);
  }
  return added;
}

}  // namespace auvnav::controllers
