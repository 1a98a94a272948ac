// ShmSegment / ShmObject in one process: create/attach, header checks and their messages,
// replacement of stale segments, clean-up and RAII unmapping.

#include "ipc/shm_segment.hpp"

#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/mman.h>
#include <unistd.h>

#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "ipc/spsc_ring.hpp"
#include "test_support.hpp"

namespace fsae::ipc {
namespace {

using test_support::ShmNameGuard;
using ::testing::AllOf;
using ::testing::HasSubstr;

struct CellV1 {
  static constexpr std::uint32_t kLayoutVersion = 1;
  std::uint64_t value = 7;
};
struct CellV2 {  // same size as CellV1, new version
  static constexpr std::uint32_t kLayoutVersion = 2;
  std::uint64_t value = 7;
};
struct BigCellV1 {  // same version as CellV1, other size
  static constexpr std::uint32_t kLayoutVersion = 1;
  std::uint64_t values[4] = {};
};
struct ThrowingCell {
  static constexpr std::uint32_t kLayoutVersion = 1;
  explicit ThrowingCell(bool do_throw) {
    if (do_throw) {
      throw std::runtime_error("construction failed");
    }
  }
  std::uint64_t value = 0;
};

// Runs `f`, expecting ShmError of `kind`; returns its message for further checks.
std::string error_of(ShmError::Kind kind, const std::function<void()>& f) {
  try {
    f();
  } catch (const ShmError& e) {
    EXPECT_EQ(static_cast<int>(e.kind()), static_cast<int>(kind)) << e.what();
    return e.what();
  }
  ADD_FAILURE() << "expected ShmError";
  return {};
}

bool name_exists(const std::string& name) {
  const int fd = ::shm_open(name.c_str(), O_RDONLY, 0);
  if (fd >= 0) {
    ::close(fd);
  }
  return fd >= 0;
}

bool mapped_in_this_process(const std::string& name) {
  std::ifstream maps("/proc/self/maps");
  const std::string needle = "/dev/shm" + name;
  for (std::string line; std::getline(maps, line);) {
    if (line.find(needle) != std::string::npos) {
      return true;
    }
  }
  return false;
}

TEST(ipc_ShmObject, AttacherSeesTheCreatorsObjectThroughItsOwnMapping) {
  const ShmNameGuard name("attach");
  auto created = ShmObject<CellV1>::create(name.name());
  EXPECT_EQ(created->value, 7u) << "the creator constructs T in place";
  auto attached = ShmObject<CellV1>::attach(name.name());
  EXPECT_NE(created.get(), attached.get()) << "a second, independent mapping";
  created->value = 1234;
  EXPECT_EQ(attached->value, 1234u);
  EXPECT_TRUE(created.segment().is_creator());
  EXPECT_FALSE(attached.segment().is_creator());
  EXPECT_EQ(attached.segment().header().creator_pid, ::getpid());
  EXPECT_EQ(attached.segment().payload_bytes(), sizeof(CellV1));
}

TEST(ipc_ShmObject, RingPushedThroughOneMappingPopsThroughAnother) {
  const ShmNameGuard name("ring");
  auto producer = ShmObject<SpscRing<std::uint64_t, 8>>::create(name.name());
  auto consumer = ShmObject<SpscRing<std::uint64_t, 8>>::attach(name.name());
  for (std::uint64_t i = 0; i < 9; ++i) {
    (void)producer->try_push(i);
  }
  EXPECT_EQ(consumer->drops(), 1u);
  std::uint64_t out = 0;
  for (std::uint64_t i = 0; i < 8; ++i) {
    ASSERT_TRUE(consumer->try_pop(out));
    EXPECT_EQ(out, i);
  }
}

TEST(ipc_ShmObject, CreateFailsWhenTheNameExistsUnlessAskedToReplace) {
  const ShmNameGuard name("exists");
  auto old_object = ShmObject<CellV1>::create(name.name());
  old_object->value = 1;
  const std::string message = error_of(ShmError::Kind::already_exists,
                                       [&] { (void)ShmObject<CellV1>::create(name.name()); });
  EXPECT_THAT(message, AllOf(HasSubstr(name.name()), HasSubstr("already exists")));

  auto replacement = ShmObject<CellV1>::create(name.name(), IfExists::replace);
  EXPECT_EQ(replacement->value, 7u);
  EXPECT_EQ(old_object->value, 1u) << "the old mapping stays valid, but is now detached";
  EXPECT_EQ(ShmObject<CellV1>::attach(name.name())->value, 7u) << "attachers get the new one";
}

TEST(ipc_ShmObject, AttachToAMissingSegmentNamesItAndTheErrno) {
  const ShmNameGuard name("missing");
  const std::string message =
      error_of(ShmError::Kind::missing, [&] { (void)ShmObject<CellV1>::attach(name.name()); });
  EXPECT_THAT(message, AllOf(HasSubstr(name.name()), HasSubstr("No such file or directory")));
}

TEST(ipc_ShmObject, AttachWithAnotherLayoutVersionFailsNamingExpectedAndFound) {
  const ShmNameGuard name("version");
  auto created = ShmObject<CellV1>::create(name.name());
  const std::string message = error_of(ShmError::Kind::version_mismatch,
                                       [&] { (void)ShmObject<CellV2>::attach(name.name()); });
  EXPECT_THAT(message, AllOf(HasSubstr(name.name()), HasSubstr("layout version"),
                             HasSubstr("expected 2, found 1")));
}

TEST(ipc_ShmObject, AttachWithAnotherPayloadSizeFailsNamingExpectedAndFound) {
  const ShmNameGuard name("size");
  auto created = ShmObject<CellV1>::create(name.name());
  const std::string message = error_of(ShmError::Kind::size_mismatch,
                                       [&] { (void)ShmObject<BigCellV1>::attach(name.name()); });
  EXPECT_THAT(message,
              AllOf(HasSubstr(name.name()), HasSubstr("expected 32 bytes, found 8 bytes")));
}

TEST(ipc_ShmSegment, UnpublishedSegmentIsNotInitialisedUntilTheCreatorPublishes) {
  const ShmNameGuard name("unpublished");
  ShmSegment creator = ShmSegment::create(name.name(), ShmObject<CellV1>::kLayout);
  const std::string message = error_of(ShmError::Kind::not_initialised, [&] {
    (void)ShmSegment::attach(name.name(), ShmObject<CellV1>::kLayout);
  });
  EXPECT_THAT(message, AllOf(HasSubstr(name.name()), HasSubstr("not initialised")));

  // An attacher that waits succeeds once the creator publishes, 20 ms later.
  std::thread publisher([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    ::new (creator.payload()) CellV1{};
    creator.publish();
  });
  auto attached = ShmObject<CellV1>::attach(name.name(), std::chrono::seconds(5));
  publisher.join();
  EXPECT_EQ(attached->value, 7u);
}

TEST(ipc_ShmSegment, EmptyFileIsNotInitialisedEvenAfterWaiting) {
  const ShmNameGuard name("empty");
  const int fd = ::shm_open(name.name().c_str(), O_RDWR | O_CREAT | O_EXCL, 0600);
  ASSERT_GE(fd, 0);
  ::close(fd);
  const std::string message = error_of(ShmError::Kind::not_initialised, [&] {
    (void)ShmObject<CellV1>::attach(name.name(), std::chrono::milliseconds(30));
  });
  EXPECT_THAT(message, AllOf(HasSubstr(name.name()), HasSubstr("0 bytes"),
                             HasSubstr("after waiting 30 ms")));
}

TEST(ipc_ShmSegment, ForeignSegmentWithTheReadyPatternFailsOnTheMagic) {
  const ShmNameGuard name("magic");
  auto created = ShmObject<CellV1>::create(name.name());
  // Corrupt the magic through a raw mapping, as another program's segment would look.
  const int fd = ::shm_open(name.name().c_str(), O_RDWR, 0);
  ASSERT_GE(fd, 0);
  void* raw = ::mmap(nullptr, sizeof(ShmHeader), PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  ::close(fd);
  ASSERT_NE(raw, MAP_FAILED);
  static_cast<ShmHeader*>(raw)->magic = 0x1234;
  ::munmap(raw, sizeof(ShmHeader));
  const std::string message =
      error_of(ShmError::Kind::bad_magic, [&] { (void)ShmObject<CellV1>::attach(name.name()); });
  EXPECT_THAT(message, AllOf(HasSubstr(name.name()), HasSubstr("found 0x1234")));
}

TEST(ipc_ShmSegment, CreatorThatNeverPublishesLeavesNoNameBehind) {
  const ShmNameGuard name("unlink");
  {
    ShmSegment creator = ShmSegment::create(name.name(), ShmObject<CellV1>::kLayout);
    EXPECT_TRUE(name_exists(name.name()));
  }
  EXPECT_FALSE(name_exists(name.name()));

  EXPECT_THROW((void)ShmObject<ThrowingCell>::create(name.name(), IfExists::fail, true),
               std::runtime_error);
  EXPECT_FALSE(name_exists(name.name())) << "T's constructor threw: no half-built segment";
  auto ok = ShmObject<ThrowingCell>::create(name.name(), IfExists::fail, false);
  EXPECT_TRUE(name_exists(name.name()));
}

TEST(ipc_ShmSegment, RemoveReportsWhetherTheNameExisted) {
  const ShmNameGuard name("remove");
  auto created = ShmObject<CellV1>::create(name.name());
  EXPECT_TRUE(ShmSegment::remove(name.name()));
  EXPECT_FALSE(ShmSegment::remove(name.name()));
  EXPECT_EQ(created->value, 7u) << "unlinking keeps existing mappings";
}

TEST(ipc_ShmSegment, DestructionUnmaps) {
  const ShmNameGuard name("unmap");
  {
    auto created = ShmObject<CellV1>::create(name.name());
    auto attached = ShmObject<CellV1>::attach(name.name());
    auto moved = std::move(attached);  // the moved-from object must not unmap twice
    EXPECT_TRUE(mapped_in_this_process(name.name()));
  }
  EXPECT_FALSE(mapped_in_this_process(name.name()));
  EXPECT_TRUE(name_exists(name.name())) << "a published segment outlives its creator object";
}

TEST(ipc_ShmSegment, RejectsNamesPosixLeavesUndefined) {
  const std::vector<std::string> bad_names = {"no_slash", "/", "/a/b", "/" + std::string(300, 'x')};
  for (const std::string& bad : bad_names) {
    const std::string message =
        error_of(ShmError::Kind::invalid_name, [&] { (void)ShmObject<CellV1>::create(bad); });
    EXPECT_THAT(message, HasSubstr("invalid name")) << bad;
  }
}

}  // namespace
}  // namespace fsae::ipc
