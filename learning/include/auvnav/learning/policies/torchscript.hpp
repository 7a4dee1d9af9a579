// Policies that travel: any actor as a TorchScript module (observation [B, 30] -> action
// [B, 3] in [-1, 1], the greedy tanh(mean)) that Python's torch.jit.load runs, and a controller
// for TorchScript policies trained anywhere (for example d3rlpy's save_policy).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <auvnav/learning/nn/networks.hpp>

namespace auvnav::learning {

// Writes `actor` to `path` as a TorchScript module of its greedy action, atomically. The module
// carries the observation layout (observation_layout, observation_version, observation_width),
// action_repeat and the provenance as JSON text (auvnav_metadata), as attributes that Python
// reads too. @throws std::runtime_error naming the file when the write fails.
void export_torchscript(Actor& actor, int action_repeat, const nlohmann::json& provenance,
                        const std::string& path);

}  // namespace auvnav::learning
