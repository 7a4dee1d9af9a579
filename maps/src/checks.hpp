// The maps layer's checks of a value at construction, with one message form:
// "WHAT: FIELD = VALUE, expected RANGE".
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>

namespace auvnav::maps::detail {

// @throws std::invalid_argument naming `what`, the field, its value and what was expected,
// unless `ok`.
inline void require(bool ok, const std::string& what, const char* field, double value,
                    const char* expected) {
  if (ok) return;
  std::ostringstream msg;
  msg << what << ": " << field << " = " << value << ", expected " << expected;
  throw std::invalid_argument(msg.str());
}

}  // namespace auvnav::maps::detail
