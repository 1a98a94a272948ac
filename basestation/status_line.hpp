#pragma once
// The one-line car status the terminal shows: state, trip reason, causes, link quality, RTT,
// and what the base is sending. Pure (formatting only).

#include <cstdint>
#include <string>

#include "basestation/base_controller.hpp"
#include "safety/link_peers.hpp"

namespace fsae::basestation {

// `stale_after_ns`: a status older than this shows as "no status".
[[nodiscard]] std::string status_line(const safety::CarStatus& car, const BaseController& base,
                                      std::int64_t now_ns, std::int64_t stale_after_ns);

// Names of the causes in a set, "+"-joined, or "-" when empty.
[[nodiscard]] std::string cause_names(std::uint32_t causes);

}  // namespace fsae::basestation
