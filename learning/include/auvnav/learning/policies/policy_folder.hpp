// Policy folders, as policies ship: actor.pt (a LibTorch archive of the actor), actor.json (the
// folder's format, observation layout, network sizes, action repeat, provenance) and, beside
// the actor, the critics (critics.pt) for controllers that choose by value. A switching policy
// of several heads holds head-K/ policy folders, the critics and select.json.
//
// Formats: actor.json's "policy_format" (kPolicyFormat). A folder without it is format 1
// (written before formats were numbered), read as format 2 with its defaults: 2 critics, action
// repeat 1. A folder of a newer format is refused by name.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <auvnav/learning/agents/settings.hpp>
#include <auvnav/learning/mdp/observation.hpp>
#include <auvnav/learning/nn/networks.hpp>

namespace auvnav::learning {

// The policy format this build writes (actor.json's "policy_format"), and the newest it reads.
inline constexpr int kPolicyFormat = 2;

// Writes actor.pt and actor.json (the config's network sizes, critic count and action repeat,
// the observation layout, `provenance`) into `dir` (created), each atomically.
// @throws std::runtime_error naming the file when a write fails.
void save_actor(Actor& actor, const SacConfig& config, const nlohmann::json& provenance,
                const std::string& dir);
// The actor of a policy folder, in eval mode.
// @throws std::runtime_error naming the file: no actor.json, another observation layout, a
// newer format, a switching policy (no single actor), an actor.pt that is absent or no LibTorch
// archive, or sizes that differ from actor.pt's.
Actor load_actor(const std::string& dir);
// Writes the critics beside a shipped actor (critics.pt, atomically, `dir` created; actor.json
// says how many). @throws std::runtime_error naming the file when the write fails.
void save_critics(EnsembleMlp& critics, const std::string& dir);
// The critics of a policy folder, frozen, built to actor.json's sizes and count.
// @throws std::runtime_error naming the file when critics.pt is absent or of other sizes, or
// when actor.json cannot be read (load_policy_meta).
EnsembleMlp load_critics(const std::string& dir);
// A switching policy of several heads as `select` flies it: head-K/ policy folders, the critics
// that choose (critics.pt), actor.json without an actor of its own (its "heads" says how many;
// load_actor refuses it) and select.json naming the heads as members and the margin a head must
// be worth to take over. actor.json is written last: the folder is complete once it says so.
// @throws std::runtime_error naming the file when a write fails.
void save_switching_policy(const std::vector<Actor*>& heads, EnsembleMlp& critics,
                           const SacConfig& config, const nlohmann::json& provenance, double margin,
                           const std::string& dir);
// actor.json of a policy folder, converted to the current format.
// @throws std::runtime_error naming the file: absent, not JSON, a format below 1 or newer than
// kPolicyFormat, another observation layout, or hidden, layers, critics or action_repeat
// missing or below 1.
nlohmann::json load_policy_meta(const std::string& dir);
// The action repeat a shipped policy was trained with (from actor.json, load_policy_meta).
// @throws std::runtime_error naming the file when actor.json is unreadable or the repeat < 1.
int load_action_repeat(const std::string& dir);
// The observation layout a policy folder's networks read (from actor.json, load_policy_meta).
const ObservationLayout& policy_layout(const std::string& dir);

}  // namespace auvnav::learning
