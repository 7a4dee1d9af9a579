// Checks for command-line values that CLI11 would otherwise take silently wrong: a number beyond
// the integer's range saturates in its conversion (--seed 99999999999999999999 became
// 9223372036854775807), and a count of 0 or less would mean "the default" to the commands.
#pragma once

#include <charconv>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <auvnav/missions/compare.hpp>

namespace auvnav::apps {

// The most tasks (episodes) a command flies or collects at once: a million tasks of ten
// controllers is a few GiB of results; more is a typo.
constexpr int kMaxTasks = 1'000'000;

// A seed: a decimal integer from 0 to 2^63 - 1, refused (with the text given) beyond it.
inline CLI::Validator seed_value() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        long long v = 0;
        const char* end = text.data() + text.size();
        const auto [stop, error] = std::from_chars(text.data(), end, v);
        if (error == std::errc::result_out_of_range)
          return "seed " + text + " is beyond 9223372036854775807 (2^63 - 1)";
        if (error != std::errc() || stop != end || v < 0)
          return "expected a seed, an integer from 0 to 9223372036854775807, got '" + text + "'";
        return {};
      },
      "SEED in [0 - 2^63-1]");
}

// A count of tasks: 1 to kMaxTasks.
inline CLI::Range task_count() {
  return CLI::Range(1, kMaxTasks);
}

// --shard K/N over `episodes` tasks, refused when no task falls to shard K: a part that flies
// nothing would write an empty result that looks complete.
inline missions::Shard task_shard(const std::string& text, int episodes) {
  const missions::Shard s = missions::parse_shard(text, "--shard");
  if (s.index >= episodes)
    throw std::runtime_error("--shard " + text + ": no task of the " + std::to_string(episodes) +
                             " falls to it (it flies tasks t with t % " + std::to_string(s.count) +
                             " == " + std::to_string(s.index) + ")");
  return s;
}

// A number in [lo, hi]: CLI::Range lets NaN through (every comparison with it is false).
inline CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) {
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (end == text.c_str() || *end != '\0' || !(x >= lo && x <= hi))
          return "Value " + text + " not in range " + CLI::detail::to_string(lo) + " to " +
                 CLI::detail::to_string(hi);
        return std::string();
      },
      "FLOAT in [" + CLI::detail::to_string(lo) + " - " + CLI::detail::to_string(hi) + "]");
}

// --controllers with each spec once: a spec given twice flew every task twice under one name,
// and its row counted both.
inline void require_distinct(const std::vector<std::string>& specs) {
  for (std::size_t i = 0; i < specs.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (specs[i] == specs[j])
        throw std::runtime_error("--controllers: '" + specs[i] +
                                 "' given twice (give a variant a parameter of its own)");
}

}  // namespace auvnav::apps
