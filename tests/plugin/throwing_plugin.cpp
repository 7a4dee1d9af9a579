// A plugin whose registration throws something that is not a std::exception: the loader must
// refuse it by name, not terminate.
#include <auvnav/controllers/registry.hpp>

namespace {
void register_nothing(auvnav::controllers::Registry&) {
  throw 7;
}
}  // namespace

AUVNAV_CONTROLLER_PLUGIN(register_nothing)
