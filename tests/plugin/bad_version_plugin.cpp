// A plugin that claims another interface version: the loader must refuse it by name.
namespace auvnav::controllers {
class Registry;
}
extern "C" __attribute__((visibility("default"))) int auvnav_plugin_interface_version() {
  return 999;
}
extern "C" __attribute__((visibility("default"))) void auvnav_plugin_register(
    auvnav::controllers::Registry*) {}
