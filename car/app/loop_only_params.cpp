#include "car/app/loop_only_params.hpp"

namespace fsae::car {

const config::Section<LoopOnlyParams>& loop_only_section() {
  using P = LoopOnlyParams;
  static const config::Section<P> section{
      "loop_only",
      {
          config::real("duration_s", &P::duration_s, "s", 0.01, 86400.0, 10.0,
                       "How long the loop-only job runs (warm-up included)"),
          config::real("synthetic_load_us", &P::synthetic_load_us, "us", 0.0, 1e6, 0.0,
                       "Busy compute time per cycle standing in for fusion and control"),
      }};
  return section;
}

}  // namespace fsae::car
