// `select`: a learned switch among controllers. Every decision (the policy folder's action
// repeat) each member proposes its next command, read as the increment it would apply after
// the vehicle's limits (what a dataset records for it), and the folder's critics choose the
// proposal of highest min_i Q(s, a); that member flies until the next decision. Every member
// sees every step and every change of target, chosen or not, so its own state (integrators,
// plans) stays current.
//
// Policy selection by a learned value over several behaviours is generalized policy
// improvement (Barreto et al. 2017): with each behaviour's own value it is at least as good as
// the best of them. Here one value learned from all their flights (IQL's, which only evaluates
// logged actions: critics that extrapolate, as CQL's or SAC's, rank unseen proposals arbitrarily).
#pragma once

#include <auvnav/controllers/registry.hpp>

namespace auvnav::learning {

// How much more, in the critics' units, another member must be worth to take over from the one
// flying, unless `margin` says otherwise; train-cql's switch_margin by default.
inline constexpr double kDefaultSwitchMargin = 1.0;
// The largest margin accepted anywhere: "never switch", finite so that sums stay numbers (the
// refusals and docs/learning.md say 1e9).
inline constexpr double kMaxSwitchMargin = 1e9;

// Registers `select` (parameters: model, a policy folder with critics.pt, default models/iql;
// among, members joined by '+': controller names, "actor" for the folder's own actor, or a
// path with a '/' to another policy folder (e.g. models/x), or a sub-folder of the model folder
// that is no controller's name; default the folder's select.json ({"among": "...", "margin": m})
// if it has one, else "actor+pid_apf+sac"; margin, how much more in the critics' units another
// member must be worth to take over, in [0, kMaxSwitchMargin], default the margin of the
// select.json that gives the members, else 1, chosen for models/iql on
// examples/suites/validation_dynamic.yaml; critics, policy folders with critics.pt joined by
// '+', whose values are averaged, default the model folder, all of one action repeat). Members
// are built by the registry that builds `select` (Registry::creating), with their default
// parameters. The factory throws controllers::ConfigError naming the parameter or the file: a
// select.json without a string `among` or with a margin out of range, fewer than two members or
// an empty one, `select` among the members, a critics folder without critics.pt, critics of
// differing action repeats, a member that cannot be built.
void register_selector_controller(controllers::Registry& registry);

// The factory of `select` with another default model folder: the shipped switching policies
// (`cql`, `cql_seed2`, `offline_select`) are select over their own folder.
controllers::Factory selector_factory(const std::string& default_model);

}  // namespace auvnav::learning
