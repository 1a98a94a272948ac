#pragma once
// The estimator's NavEstimate to control's Estimate and sensor health: the position into the
// map's frame, corrected by the landmarks' offset (control/localisation). Pure.

#include <cstdint>

#include "car/adapt/sightings.hpp"
#include "control/control_step.hpp"
#include "estimation/eskf/eskf_types.hpp"

namespace fsae::car::adapt {

[[nodiscard]] control::Estimate to_control_estimate(const estimation::NavEstimate& e,
                                                    const MapFrames& frames,
                                                    const control::map::EnuPoint& landmark_offset,
                                                    std::int64_t now_ns);

// Without a map: the position stays in the run's frame.
[[nodiscard]] control::Estimate to_control_estimate(const estimation::NavEstimate& e,
                                                    std::int64_t now_ns) noexcept;

// The estimator's own staleness flags; the low-level board is judged by the cycle.
[[nodiscard]] control::supervision::SensorHealth to_sensor_health(const estimation::NavEstimate& e,
                                                                  bool lowlevel_stale) noexcept;

}  // namespace fsae::car::adapt
