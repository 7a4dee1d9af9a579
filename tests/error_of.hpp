// The message of the exception that f throws, for tests that check what an error names.
#pragma once

#include <exception>
#include <string>

namespace auvnav::test_support {

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace auvnav::test_support
