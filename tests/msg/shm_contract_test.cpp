// The shared-memory contract (issue 16), one typed suite with every struct that crosses a
// process an instance: the records in fsae-control's and fsae-watchdog's segments, the run
// directory's records (written by fsae-control, read by fsae-replay and fsae-mcap), and the
// two segment layouts. The sizes and alignments are recorded here per layout version, apart
// from the headers' own static_asserts, so a layout that changes without a version bump fails
// here even if its static_assert was edited along with it. A version bump updates its line.
#include <gtest/gtest.h>

#include <cstddef>
#include <string>
#include <type_traits>

#include "ipc/shm_segment.hpp"
#include "msg/actuator_command.hpp"
#include "msg/control_segment.hpp"
#include "msg/cycle_record.hpp"
#include "msg/safety_segment.hpp"

namespace fsae::msg {
namespace {

// What each layout looked like at its current version: name, version, size and alignment.
template <class T>
struct Recorded;
#define FSAE_RECORDED(T, version, size, align)           \
  template <>                                            \
  struct Recorded<T> {                                   \
    static constexpr const char* kName = #T;             \
    static constexpr std::uint32_t kVersion = (version); \
    static constexpr std::size_t kSize = (size);         \
    static constexpr std::size_t kAlign = (align);       \
  }
FSAE_RECORDED(ControlHeartbeat, 1, 40, 8);
FSAE_RECORDED(WatchdogStatus, 5, 200, 8);
FSAE_RECORDED(VehicleState, 2, 200, 8);
FSAE_RECORDED(OperatorCommand, 1, 48, 8);
FSAE_RECORDED(OperatorReply, 1, 104, 8);
FSAE_RECORDED(Map, 2, 262208, 8);  // 2: waypoint edges, racing line (issue 17)
FSAE_RECORDED(ScanSnapshot, 1, 8240, 8);
FSAE_RECORDED(ActuatorCommand, 1, 56, 8);
FSAE_RECORDED(CycleRecord, 2, 376, 8);
FSAE_RECORDED(RunEvent, 1, 80, 8);
// The segments: their cells are cache-line aligned (ipc/seqlock.hpp, ipc/spsc_ring.hpp).
FSAE_RECORDED(ControlShm, 102010102, 546048, 128);
FSAE_RECORDED(SafetyShm, 1005, 384, 128);
#undef FSAE_RECORDED

template <class T>
constexpr std::uint32_t version_of() {
  if constexpr (requires { T::kLayoutVersion; }) {
    return T::kLayoutVersion;
  } else {
    return T::kVersion;
  }
}

template <class T>
class ShmContract : public testing::Test {};

struct RecordedNames {
  template <class T>
  // NOLINTNEXTLINE(readability-identifier-naming): GoogleTest's NameGenerator API
  static std::string GetName(int) {
    return Recorded<T>::kName;
  }
};

using Layouts = testing::Types<ControlHeartbeat, WatchdogStatus, VehicleState, OperatorCommand,
                               OperatorReply, Map, ScanSnapshot, ActuatorCommand, CycleRecord,
                               RunEvent, ControlShm, SafetyShm>;
TYPED_TEST_SUITE(ShmContract, Layouts, RecordedNames);

TYPED_TEST(ShmContract, TheVersionIsTheRecordedOne) {
  using T = TypeParam;
  EXPECT_EQ(version_of<T>(), Recorded<T>::kVersion)
      << Recorded<T>::kName << ": a new version records its size and alignment here";
}

TYPED_TEST(ShmContract, SizeAndAlignmentAreThoseOfItsVersion) {
  using T = TypeParam;
  EXPECT_EQ(sizeof(T), Recorded<T>::kSize) << Recorded<T>::kName << " version " << version_of<T>()
                                           << ": the layout changed without a version bump";
  EXPECT_EQ(alignof(T), Recorded<T>::kAlign) << Recorded<T>::kName << " version " << version_of<T>()
                                             << ": the alignment changed without a version bump";
}

TYPED_TEST(ShmContract, CrossesAProcessByCopy) {
  using T = TypeParam;
  // Copied byte for byte into shared memory or a file, read by another program.
  EXPECT_TRUE(std::is_trivially_copyable_v<T>) << Recorded<T>::kName;
  EXPECT_TRUE(std::is_standard_layout_v<T>) << Recorded<T>::kName;
  EXPECT_TRUE(std::is_trivially_destructible_v<T>) << Recorded<T>::kName;
  // mmap places a segment at a page boundary, so no alignment beyond a page holds.
  EXPECT_LE(alignof(T), 4096U) << Recorded<T>::kName;
}

TYPED_TEST(ShmContract, ARecordSaysItsVersionInItsFirstWord) {
  using T = TypeParam;
  if constexpr (requires(T t) { t.version; }) {
    // A reader checks the version before it trusts any other field.
    EXPECT_EQ(offsetof(T, version), 0U) << Recorded<T>::kName;
    EXPECT_TRUE((std::is_same_v<decltype(T::version), std::uint32_t>)) << Recorded<T>::kName;
  } else if constexpr (requires { T::kLayoutVersion; }) {
    // A segment: ipc::ShmObject writes its layout (version, size, alignment) into the
    // segment's header and refuses to attach on any difference.
    EXPECT_TRUE(ipc::ShmPayload<T>) << Recorded<T>::kName;
    EXPECT_EQ(ipc::ShmObject<T>::kLayout.version, version_of<T>()) << Recorded<T>::kName;
  } else if constexpr (std::is_same_v<T, Map>) {
    // A map travels only inside ControlShm's slots, whose segment version carries its version.
    EXPECT_EQ(ControlShm::kLayoutVersion % 100, version_of<T>()) << Recorded<T>::kName;
  } else if constexpr (std::is_same_v<T, RunEvent>) {
    // events.bin names the version and the record size once, in its RunFileHeader, which
    // fsae-replay reads first (msg/cycle_record.hpp).
    EXPECT_EQ(offsetof(RunFileHeader, version), sizeof RunFileHeader::magic);
    EXPECT_EQ(offsetof(RunFileHeader, record_bytes), sizeof RunFileHeader::magic + 4);
  } else {
    ADD_FAILURE() << Recorded<T>::kName << " carries no version a reader could check";
  }
}

}  // namespace
}  // namespace fsae::msg
