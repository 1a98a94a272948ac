// The default-deny contract (machine_contract.hpp) for the pure machines: the safety
// supervisor and control's supervision. The watchdog's instance, which runs the real
// Watchdog::cycle over sockets and shared memory, is watchdog_contract_test.cpp.
#include "tests/properties/machine_contract.hpp"

#include "tests/properties/control_adapter.hpp"
#include "tests/properties/supervisor_adapter.hpp"

namespace fsae::props {
namespace {

using PureMachines = testing::Types<SupervisorAdapter, ControlAdapter>;
INSTANTIATE_TYPED_TEST_SUITE_P(Pure, DefaultDeny, PureMachines, MachineNames);

}  // namespace
}  // namespace fsae::props
