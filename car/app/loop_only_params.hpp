#pragma once
// The [loop_only] parameters: the jitter-measurement job of `fsae-control --loop-only`.

#include "config/params.hpp"

namespace fsae::car {

struct LoopOnlyParams {
  double duration_s;
  double synthetic_load_us;
};

const config::Section<LoopOnlyParams>& loop_only_section();

}  // namespace fsae::car
