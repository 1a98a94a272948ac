#pragma once
// The arming sequence shortened for tests, in one place: the process tests and the
// fault-injection bench pass it to fsae-watchdog as --set options, the in-process rigs load
// it into their SafetyParams. The ready delay is not here: it stays at the rule's 5 s floor.
#include <array>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "config/params.hpp"
#include "safety/safety_params.hpp"

namespace fsae::safety::test {

// [safety] key, value: about 0.2 s from the press to Ready instead of about 20 s.
inline constexpr std::array<std::pair<std::string_view, std::string_view>, 6> kFastArming{{
    {"arm_debounce_s", "0.01"},
    {"arm_hold_s", "0.05"},
    {"relay_settle_s", "0.01"},
    {"arm_confirm_s", "0.05"},
    {"arm_settle_s", "0.05"},
    {"release_settle_s", "0.05"},
}};

inline std::vector<std::string> fast_arming_args() {
  std::vector<std::string> args;
  for (const auto& [key, value] : kFastArming) {
    args.emplace_back("--set");
    args.push_back("safety." + std::string(key) + "=" + std::string(value));
  }
  return args;
}

inline SupervisorConfig fast_config() {
  SafetyParams p{};
  config::Loader loader;
  loader.bind(safety_section(), p);
  for (const auto& [key, value] : kFastArming) loader.set("safety." + std::string(key), value);
  return to_supervisor_config(p);
}

}  // namespace fsae::safety::test
