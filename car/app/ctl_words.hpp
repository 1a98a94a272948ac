#pragma once
// The words of `fsae-control ctl ...` (the operator's commands until fsae-operator exists),
// parsed into what the tool does: one OperatorCommand for the control segment's ring (all but
// seq, sent_ns and, for load-map, the slot and generation, which the tool fills in), a map file
// to read first, or a status read. Pure; a malformed word is an error naming it.

#include <span>
#include <string>

#include "msg/operator_command.hpp"

namespace fsae::car {

enum class CtlAction { command, load_map, status };

struct CtlRequest {
  CtlAction action = CtlAction::command;
  msg::OperatorCommand command{};  // kind and its fields set; version set
  std::string map_file;            // load_map only
};

struct CtlParse {
  bool ok = false;
  CtlRequest request;
  std::string error;  // e.g. "drive: THROTTLE must be a number in [0, 1], got '2'"
};

inline constexpr const char* kCtlUsage =
    "words: mode idle|record|manual|stopped | mode autonomous [--laps N] | load-map FILE | "
    "drive STEER THROTTLE BRAKE (-1..1 0..1 0..1) | save-recording | status";

[[nodiscard]] CtlParse parse_ctl_words(std::span<const std::string> words);

}  // namespace fsae::car
