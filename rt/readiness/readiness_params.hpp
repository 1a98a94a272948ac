#pragma once
// The [rtcheck] parameters of the readiness check (fsae-rtcheck and fsae-control's start-up).

#include <string>

#include "config/params.hpp"

namespace fsae::rt {

struct ReadinessParams {
  std::string root;
};

const config::Section<ReadinessParams>& readiness_section();

}  // namespace fsae::rt
