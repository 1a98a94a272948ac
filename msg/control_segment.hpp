#pragma once
// fsae-control's shared-memory segment, which it creates at start-up: the vehicle state it
// publishes every cycle, the operator's command ring and control's reply ring, and the two map
// slots of the double buffer. A map is published by writing it into the slot the loop is not
// driving (the vehicle state's map_generation tells which generation is loaded; the sender
// alternates slots) and then sending load_map naming the slot. The latest lidar scan for the
// live view is a cell of its own, stored at the scan rate. Single writer per cell and ring,
// no locks in shared memory.

#include <array>
#include <cstdint>

#include "ipc/seqlock.hpp"
#include "ipc/spsc_ring.hpp"
#include "msg/map.hpp"
#include "msg/operator_command.hpp"
#include "msg/scan_snapshot.hpp"
#include "msg/vehicle_state.hpp"

namespace fsae::msg {

inline constexpr std::size_t kOperatorRingSlots = 64;

struct ControlShm {
  // 100'000'000 * ScanSnapshot: the scan cell came with issue 14 (layout 1010101 before).
  static constexpr std::uint32_t kLayoutVersion =
      100'000'000 * ScanSnapshot::kVersion + 1'000'000 * VehicleState::kVersion +
      10'000 * OperatorCommand::kVersion + 100 * OperatorReply::kVersion + Map::kVersion;
  ipc::Seqlock<VehicleState> state;
  ipc::SpscRing<OperatorCommand, kOperatorRingSlots> commands;  // operator -> control
  ipc::SpscRing<OperatorReply, kOperatorRingSlots> replies;     // control -> operator
  std::array<Map, 2> map_slots;     // written by the operator, read by control on load_map
  ipc::Seqlock<ScanSnapshot> scan;  // control -> operator, at the scan rate
};

inline constexpr const char* kDefaultControlShmName = "/fsae_control";

}  // namespace fsae::msg
