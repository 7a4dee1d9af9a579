// Policies that travel: any actor as a TorchScript module (observation [B, 30] -> action
// [B, 3] in [-1, 1], the greedy tanh(mean)) that Python's torch.jit.load runs, a switching
// policy of several heads as one module that chooses as `select` does, and a controller for
// TorchScript policies trained anywhere (for example d3rlpy's save_policy).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include <auvnav/learning/nn/networks.hpp>

namespace auvnav::learning {

// Writes `actor` to `path` as a TorchScript module of its greedy action, atomically. The module
// carries the observation layout (observation_layout, observation_version, observation_width),
// action_repeat and the provenance as JSON text (auvnav_metadata), as attributes that Python
// reads too. @throws std::runtime_error naming the file when the write fails.
void export_torchscript(Actor& actor, const ObservationLayout& layout, int action_repeat,
                        const nlohmann::json& provenance, const std::string& path);

// Whether the policy folder `dir` is a switching policy (actor.json with "heads": no single actor,
// flown by `select` over its select.json's members).
// @throws std::runtime_error naming the file when actor.json cannot be read (load_policy_meta).
bool is_switching_policy(const std::string& dir);

// Writes the switching policy of folder `dir` to `path` as one TorchScript module that decides as
// `select:model=DIR` flies it: every head proposes its greedy action, each proposal is valued as
// the increment the vehicle would apply after its actuator limits (read from the observation's
// previous command, the REMUS 100's default limits), by the min over the folder's critics, in
// float32; the head flying keeps the vehicle unless another is worth select.json's margin more
// (the first decision takes the best). Methods (B observations at a time, any float dtype, read
// as float32):
//   forward(obs [B, 30]) -> action [B, 3]: the chosen head's action, the head kept in attribute
//     `head` ([B] int64, empty after reset()) between calls; a batch of another size than the
//     kept head's is refused until reset();
//   reset(): forgets the head (a new episode);
//   decide(obs [B, 30], previous_head [B] int64, -1 for none) -> (action [B, 3], head [B],
//     values [B, K]): the same choice without state;
//   proposals(obs) -> [B, K, 3], every head's action; applied(obs, actions [B, K, 3]) -> [B, K, 3],
//     the increments after the limits; values(obs, applied) -> [B, K], min over the critics.
// One call is one decision: the caller holds the action for action_repeat steps, as for an
// exported actor. Attributes: the layout's, action_repeat, heads, among, margin (a float the
// caller may change), the limits (buffers low, high, rate; held_scale and held_offset decode
// the held command from the observation, action_scale is an action's unit), auvnav_metadata
// (`provenance` and select.json's among and margin, under "select", as JSON text).
// @throws std::runtime_error naming the file or the member: no switching policy, a select.json
// that is unreadable or whose margin is outside [0, kMaxSwitchMargin], a member that is a
// controller rather than a policy folder, a member deciding at another action repeat than the
// critics, a head or critics that cannot be loaded, a failed write.
void export_switching_torchscript(const std::string& dir, const nlohmann::json& provenance,
                                  const std::string& path);

}  // namespace auvnav::learning
