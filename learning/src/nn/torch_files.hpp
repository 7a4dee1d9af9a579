// Reading a tensor file of a checkpoint (LibTorch's torch::load) with the file named in every
// failure: LibTorch's own messages ("PytorchStreamReader failed reading zip archive", "open file
// failed because of errno 2") name no file of ours, or none at all. Private to learning.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

#include <torch/torch.h>

namespace auvnav::learning::detail {

// @throws std::runtime_error naming `path` and `what` ("an optimizer state") when it is missing
// or LibTorch cannot read it.
template <class Value>
void load_torch_file(Value& value, const std::string& path, const char* what) {
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(path + ": missing (expected " + std::string(what) +
                             " of the checkpoint)");
  try {
    torch::load(value, path);
  } catch (const c10::Error& e) {
    throw std::runtime_error(path + ": cannot be read as " + std::string(what) + " (" +
                             e.what_without_backtrace() + ")");
  }
}

}  // namespace auvnav::learning::detail
