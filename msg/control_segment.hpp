#pragma once
// fsae-control's shared-memory segment, which it creates at start-up: the vehicle state it
// publishes every cycle, the operator's command ring and control's reply ring, and the two map
// slots of the double buffer. A map is published by writing it into the slot the loop is not
// driving (the vehicle state's map_generation tells which generation is loaded; the sender
// alternates slots) and then sending load_map naming the slot. Single writer per cell and ring,
// no locks in shared memory.

#include <array>
#include <cstdint>

#include "ipc/seqlock.hpp"
#include "ipc/spsc_ring.hpp"
#include "msg/map.hpp"
#include "msg/operator_command.hpp"
#include "msg/vehicle_state.hpp"

namespace fsae::msg {

inline constexpr std::size_t kOperatorRingSlots = 64;

struct ControlShm {
  static constexpr std::uint32_t kLayoutVersion = 1'000'000 * VehicleState::kVersion +
                                                  10'000 * OperatorCommand::kVersion +
                                                  100 * OperatorReply::kVersion + Map::kVersion;
  ipc::Seqlock<VehicleState> state;
  ipc::SpscRing<OperatorCommand, kOperatorRingSlots> commands;  // operator -> control
  ipc::SpscRing<OperatorReply, kOperatorRingSlots> replies;     // control -> operator
  std::array<Map, 2> map_slots;  // written by the operator, read by control on load_map
};

inline constexpr const char* kDefaultControlShmName = "/fsae_control";

}  // namespace fsae::msg
