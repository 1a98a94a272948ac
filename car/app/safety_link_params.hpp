#pragma once
// The [safety_link] parameters: how fsae-control reaches the watchdog's shared-memory segment,
// into which its loop writes the control heartbeat every cycle.

#include <string>

#include "config/params.hpp"

namespace fsae::car {

struct SafetyLinkParams {
  std::string shm_name;  // "" = no watchdog: the loop writes no heartbeat
  double attach_wait_s;
};

const config::Section<SafetyLinkParams>& safety_link_section();

}  // namespace fsae::car
