#pragma once
// POSIX shared-memory segments (shm_open + mmap) with a self-describing header, and a typed
// wrapper that constructs one object in place.
//
// Start-up code, not real-time: every function here may allocate, make system calls and throw
// ShmError. After create/attach the mapped object itself is used without system calls, and the
// mapping is populated up front (MAP_POPULATE) so the RT loop takes no page faults on it
// (research/realtime.md §4.2).
//
// Segment layout: [ShmHeader][padding][payload]. The creator writes the header, constructs the
// payload, then publishes by storing kStateReady with release; an attacher checks the state
// with acquire before it trusts anything else, so it never sees a half-constructed object.
// There is no lock in the segment: a process that dies holding a lock in shared memory wedges
// everyone else (iceoryx issues, research/realtime.md §2.9).

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace fsae::ipc {

class ShmError : public std::runtime_error {
 public:
  enum class Kind {
    invalid_name,      // not "/name" with no other '/'
    already_exists,    // create(IfExists::fail) found a segment of that name
    missing,           // attach found no segment of that name
    not_initialised,   // too small for a header, or the creator has not published (or died)
    bad_magic,         // published, but not one of our segments
    version_mismatch,  // payload layout version differs
    size_mismatch,     // payload size, alignment offset or file size differs
    system,            // any other failing system call (the message carries errno's text)
  };
  ShmError(Kind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  [[nodiscard]] Kind kind() const noexcept { return kind_; }

 private:
  Kind kind_;
};

// The header at offset 0 of every segment. Its own format is identified by the magic, so a
// change here means a new magic.
struct ShmHeader {
  static constexpr std::uint64_t kMagic = 0x314d48534541'5346;  // "FSAESHM1" little-endian
  // An arbitrary pattern rather than 1, so that neither zero-fill nor a foreign segment's
  // small integer reads as "ready".
  static constexpr std::uint32_t kStateReady = 0x52454459;
  std::atomic<std::uint32_t> state;  // 0 after ftruncate; kStateReady once published
  std::uint32_t layout_version;      // payload's kLayoutVersion
  std::uint64_t magic;
  std::uint64_t payload_offset;
  std::uint64_t payload_bytes;
  std::int64_t creator_pid;  // diagnostics only: named in error messages
};
static_assert(std::is_standard_layout_v<ShmHeader>);
static_assert(std::atomic<std::uint32_t>::is_always_lock_free);

// What a payload must look like; an attacher must expect exactly the creator's values.
struct ShmLayout {
  std::uint32_t version;
  std::size_t payload_bytes;
  std::size_t payload_align;
};

enum class IfExists {
  fail,     // throw ShmError(already_exists)
  replace,  // unlink the old name first (a stale segment of a crashed run); processes still
            // mapping the old segment keep it, but new attachers get the new one
};

class ShmSegment {
 public:
  // Creates and maps `name` (e.g. "/fsae_rt_state") with an unpublished header; the caller
  // constructs the payload, then calls publish(). If this object is destroyed before
  // publish(), the name is unlinked again, so a failed start-up leaves nothing behind.
  [[nodiscard]] static ShmSegment create(const std::string& name, const ShmLayout& layout,
                                         IfExists if_exists = IfExists::fail, mode_t mode = 0600);

  // Maps an existing, published segment after checking magic, layout version and sizes.
  // Blocking: when wait_for > 0, keeps retrying a missing or unpublished segment (sleeping
  // 1 ms between tries) until that much time has passed, for processes started in any order.
  [[nodiscard]] static ShmSegment attach(const std::string& name, const ShmLayout& layout,
                                         std::chrono::milliseconds wait_for = {});

  // Unlinks the name; existing mappings stay valid. Returns false if there was no such name.
  static bool remove(const std::string& name);

  ShmSegment(ShmSegment&& other) noexcept;
  ShmSegment& operator=(ShmSegment&& other) noexcept;
  ShmSegment(const ShmSegment&) = delete;
  ShmSegment& operator=(const ShmSegment&) = delete;
  ~ShmSegment();  // unmaps; unlinks only a created segment that was never published

  // Creator only: marks the payload constructed (release), making it attachable.
  void publish() noexcept;

  [[nodiscard]] void* payload() const noexcept { return payload_; }
  [[nodiscard]] std::size_t payload_bytes() const noexcept { return payload_bytes_; }
  [[nodiscard]] const std::string& name() const noexcept { return name_; }
  [[nodiscard]] bool is_creator() const noexcept { return creator_; }
  [[nodiscard]] const ShmHeader& header() const noexcept;

  // Where the payload starts: after the header, on its own cache line, aligned for it.
  [[nodiscard]] static std::size_t payload_offset(std::size_t payload_align) noexcept;

 private:
  ShmSegment(std::string name, void* base, std::size_t mapped_bytes, bool creator) noexcept;
  void release() noexcept;

  std::string name_;
  void* base_ = nullptr;
  std::size_t mapped_bytes_ = 0;
  void* payload_ = nullptr;
  std::size_t payload_bytes_ = 0;
  bool creator_ = false;
  bool published_ = false;
};

// A type that can be the whole payload of a segment. Trivially destructible because nobody
// is guaranteed to run its destructor (processes die; the segment outlives them).
template <typename T>
concept ShmPayload =
    std::is_standard_layout_v<T> && std::is_trivially_destructible_v<T> && requires {
  { T::kLayoutVersion } -> std::convertible_to<std::uint32_t>;
};

// One T in its own segment. The creator constructs T in place; attachers map the same object.
// A segment holding several objects is a struct with its own kLayoutVersion, e.g.
//   struct RtToWatchdog { static constexpr uint32_t kLayoutVersion = 1;
//                         SpscRing<Event, 256> events; Seqlock<State> state; };
// Note: the version check cannot see a change of T's fields that keeps sizeof(T); bump
// kLayoutVersion whenever a shared type changes.
template <ShmPayload T>
class ShmObject {
  static_assert(alignof(T) <= 4096, "mmap only guarantees page alignment");

 public:
  static constexpr ShmLayout kLayout{static_cast<std::uint32_t>(T::kLayoutVersion), sizeof(T),
                                     alignof(T)};

  template <typename... Args>
  [[nodiscard]] static ShmObject create(const std::string& name,
                                        IfExists if_exists = IfExists::fail, Args&&... args) {
    ShmSegment segment = ShmSegment::create(name, kLayout, if_exists);
    // If T's constructor throws, ~ShmSegment unlinks the unpublished segment.
    T* object = ::new (segment.payload()) T(std::forward<Args>(args)...);
    segment.publish();
    return ShmObject(std::move(segment), object);
  }

  // Blocking up to wait_for, like ShmSegment::attach.
  [[nodiscard]] static ShmObject attach(const std::string& name,
                                        std::chrono::milliseconds wait_for = {}) {
    ShmSegment segment = ShmSegment::attach(name, kLayout, wait_for);
    // Another process constructed the object; launder tells the compiler this is a T.
    T* object = std::launder(static_cast<T*>(segment.payload()));
    return ShmObject(std::move(segment), object);
  }

  [[nodiscard]] T& operator*() const noexcept { return *object_; }
  [[nodiscard]] T* operator->() const noexcept { return object_; }
  [[nodiscard]] T* get() const noexcept { return object_; }
  [[nodiscard]] const ShmSegment& segment() const noexcept { return segment_; }

 private:
  ShmObject(ShmSegment segment, T* object) noexcept
      : segment_(std::move(segment)), object_(object) {}

  ShmSegment segment_;
  T* object_;
};

}  // namespace fsae::ipc
