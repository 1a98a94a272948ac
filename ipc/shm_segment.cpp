#include "ipc/shm_segment.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdio>
#include <system_error>
#include <thread>

#include "ipc/layout.hpp"

namespace fsae::ipc {
namespace {

using Kind = ShmError::Kind;

// mmap returns page-aligned memory, so any payload alignment up to a page can be honoured.
constexpr std::size_t kMaxPayloadAlign = 4096;

std::string hex(std::uint64_t value) {
  char buf[24];
  (void)std::snprintf(buf, sizeof buf, "0x%llx", static_cast<unsigned long long>(value));
  return buf;
}

[[noreturn]] void fail(Kind kind, const std::string& name, const std::string& what) {
  throw ShmError(kind, "shm segment '" + name + "': " + what);
}

[[noreturn]] void fail_errno(const std::string& name, const std::string& call, int err) {
  fail(err == ENOENT ? Kind::missing : Kind::system, name,
       call + " failed: " + std::generic_category().message(err));
}

void check_name(const std::string& name) {
  // POSIX leaves names without exactly one leading '/' implementation-defined (shm_open(3)).
  if (name.size() < 2 || name.front() != '/' || name.find('/', 1) != std::string::npos ||
      name.size() > NAME_MAX) {
    fail(Kind::invalid_name, name,
         "invalid name: expected \"/name\" with no other '/' and at most 255 characters");
  }
}

void check_layout(const std::string& name, const ShmLayout& layout) {
  const std::size_t align = layout.payload_align;
  if (layout.payload_bytes == 0 || align == 0 || (align & (align - 1)) != 0 ||
      align > kMaxPayloadAlign) {
    throw std::invalid_argument("shm segment '" + name + "': payload must be non-empty with a " +
                                "power-of-two alignment of at most 4096, got " +
                                std::to_string(layout.payload_bytes) + " bytes aligned to " +
                                std::to_string(align));
  }
}

class FdGuard {
 public:
  explicit FdGuard(int fd) noexcept : fd_(fd) {}
  FdGuard(const FdGuard&) = delete;
  FdGuard& operator=(const FdGuard&) = delete;
  ~FdGuard() { ::close(fd_); }  // the mapping stays valid after close (mmap(2))
  [[nodiscard]] int get() const noexcept { return fd_; }

 private:
  int fd_;
};

void* map(const std::string& name, int fd, std::size_t bytes) {
  // MAP_POPULATE faults every page in now, at start-up, instead of in the RT loop.
  void* base = ::mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_POPULATE, fd, 0);
  if (base == MAP_FAILED) {
    fail_errno(name, "mmap of " + std::to_string(bytes) + " bytes", errno);
  }
  return base;
}

}  // namespace

std::size_t ShmSegment::payload_offset(std::size_t payload_align) noexcept {
  const std::size_t start =
      sizeof(ShmHeader) > kCacheLineBytes ? sizeof(ShmHeader) : kCacheLineBytes;
  const std::size_t align = payload_align == 0 ? 1 : payload_align;
  return (start + align - 1) / align * align;
}

ShmSegment ShmSegment::create(const std::string& name, const ShmLayout& layout, IfExists if_exists,
                              mode_t mode) {
  check_name(name);
  check_layout(name, layout);
  if (if_exists == IfExists::replace && ::shm_unlink(name.c_str()) != 0 && errno != ENOENT) {
    fail_errno(name, "shm_unlink (replacing the old segment)", errno);
  }
  const int fd = ::shm_open(name.c_str(), O_RDWR | O_CREAT | O_EXCL | O_CLOEXEC, mode);
  if (fd < 0) {
    const int err = errno;
    if (err == EEXIST) {
      fail(Kind::already_exists, name,
           "already exists (a stale segment from a crashed run?); remove it or create with "
           "IfExists::replace");
    }
    fail_errno(name, "shm_open(O_CREAT | O_EXCL)", err);
  }
  FdGuard guard(fd);
  const std::size_t offset = payload_offset(layout.payload_align);
  const std::size_t total = offset + layout.payload_bytes;
  if (::ftruncate(fd, static_cast<off_t>(total)) != 0) {
    const int err = errno;
    ::shm_unlink(name.c_str());
    fail_errno(name, "ftruncate to " + std::to_string(total) + " bytes", err);
  }
  void* base = nullptr;
  try {
    base = map(name, fd, total);
  } catch (...) {
    ::shm_unlink(name.c_str());
    throw;
  }
  // From here the segment object owns the name: it unlinks it unless publish() is reached.
  ShmSegment segment(name, base, total, /*creator=*/true);
  ::new (base) ShmHeader{{0},    layout.version,       ShmHeader::kMagic,
                         offset, layout.payload_bytes, static_cast<std::int64_t>(::getpid())};
  segment.payload_ = static_cast<char*>(base) + offset;
  segment.payload_bytes_ = layout.payload_bytes;
  return segment;
}

namespace {

// One attempt; ShmSegment::attach retries the missing and not_initialised outcomes.
struct Mapped {
  void* base;
  std::size_t bytes;
};

Mapped try_attach(const std::string& name, const ShmLayout& layout) {
  const int fd = ::shm_open(name.c_str(), O_RDWR | O_CLOEXEC, 0);
  if (fd < 0) {
    fail_errno(name, "shm_open", errno);
  }
  FdGuard guard(fd);
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    fail_errno(name, "fstat", errno);
  }
  const auto file_bytes = static_cast<std::size_t>(st.st_size);
  if (file_bytes < sizeof(ShmHeader)) {
    fail(Kind::not_initialised, name,
         "not initialised: " + std::to_string(file_bytes) + " bytes, smaller than the " +
             std::to_string(sizeof(ShmHeader)) +
             "-byte header (creator still starting, or not an fsae segment)");
  }
  void* base = map(name, fd, file_bytes);
  try {
    const auto& h = *std::launder(static_cast<const ShmHeader*>(base));
    // Acquire pairs with publish(): only after this are the other header fields and the
    // payload complete.
    const std::uint32_t state = h.state.load(std::memory_order_acquire);
    if (state != ShmHeader::kStateReady) {
      fail(Kind::not_initialised, name,
           "not initialised: state " + hex(state) + ", expected " + hex(ShmHeader::kStateReady) +
               " (creator still constructing it, or died while doing so)");
    }
    if (h.magic != ShmHeader::kMagic) {
      fail(Kind::bad_magic, name,
           "bad magic: expected " + hex(ShmHeader::kMagic) + ", found " + hex(h.magic) +
               " (not an fsae segment, or another header format)");
    }
    const std::string creator = " (created by pid " + std::to_string(h.creator_pid) + ")";
    if (h.layout_version != layout.version) {
      fail(Kind::version_mismatch, name,
           "layout version mismatch: expected " + std::to_string(layout.version) + ", found " +
               std::to_string(h.layout_version) + creator);
    }
    if (h.payload_bytes != layout.payload_bytes) {
      fail(Kind::size_mismatch, name,
           "payload size mismatch: expected " + std::to_string(layout.payload_bytes) +
               " bytes, found " + std::to_string(h.payload_bytes) + " bytes" + creator);
    }
    const std::size_t offset = ShmSegment::payload_offset(layout.payload_align);
    if (h.payload_offset != offset) {
      fail(Kind::size_mismatch, name,
           "payload offset mismatch: expected " + std::to_string(offset) + ", found " +
               std::to_string(h.payload_offset) + creator);
    }
    if (file_bytes < offset + layout.payload_bytes) {
      fail(Kind::size_mismatch, name,
           "file size mismatch: expected at least " +
               std::to_string(offset + layout.payload_bytes) + " bytes, found " +
               std::to_string(file_bytes) + creator);
    }
  } catch (...) {
    ::munmap(base, file_bytes);
    throw;
  }
  return {base, file_bytes};
}

}  // namespace

ShmSegment ShmSegment::attach(const std::string& name, const ShmLayout& layout,
                              std::chrono::milliseconds wait_for) {
  check_name(name);
  check_layout(name, layout);
  const auto deadline = std::chrono::steady_clock::now() + wait_for;
  for (;;) {
    try {
      const Mapped m = try_attach(name, layout);
      ShmSegment segment(name, m.base, m.bytes, /*creator=*/false);
      segment.payload_ = static_cast<char*>(m.base) + payload_offset(layout.payload_align);
      segment.payload_bytes_ = layout.payload_bytes;
      return segment;
    } catch (const ShmError& e) {
      const bool retryable = e.kind() == Kind::missing || e.kind() == Kind::not_initialised;
      if (!retryable || wait_for.count() <= 0) {
        throw;
      }
      if (std::chrono::steady_clock::now() >= deadline) {
        throw ShmError(e.kind(), std::string(e.what()) + " (still so after waiting " +
                                     std::to_string(wait_for.count()) + " ms)");
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

bool ShmSegment::remove(const std::string& name) {
  check_name(name);
  if (::shm_unlink(name.c_str()) == 0) {
    return true;
  }
  if (errno == ENOENT) {
    return false;
  }
  fail_errno(name, "shm_unlink", errno);
}

ShmSegment::ShmSegment(std::string name, void* base, std::size_t mapped_bytes,
                       bool creator) noexcept
    : name_(std::move(name)), base_(base), mapped_bytes_(mapped_bytes), creator_(creator) {}

ShmSegment::ShmSegment(ShmSegment&& other) noexcept
    : name_(std::move(other.name_)),
      base_(std::exchange(other.base_, nullptr)),
      mapped_bytes_(std::exchange(other.mapped_bytes_, 0)),
      payload_(std::exchange(other.payload_, nullptr)),
      payload_bytes_(std::exchange(other.payload_bytes_, 0)),
      creator_(other.creator_),
      published_(other.published_) {}

ShmSegment& ShmSegment::operator=(ShmSegment&& other) noexcept {
  if (this != &other) {
    release();
    name_ = std::move(other.name_);
    base_ = std::exchange(other.base_, nullptr);
    mapped_bytes_ = std::exchange(other.mapped_bytes_, 0);
    payload_ = std::exchange(other.payload_, nullptr);
    payload_bytes_ = std::exchange(other.payload_bytes_, 0);
    creator_ = other.creator_;
    published_ = other.published_;
  }
  return *this;
}

ShmSegment::~ShmSegment() {
  release();
}

void ShmSegment::release() noexcept {
  if (base_ == nullptr) {
    return;
  }
  ::munmap(base_, mapped_bytes_);
  if (creator_ && !published_) {
    ::shm_unlink(name_.c_str());
  }
  base_ = nullptr;
  payload_ = nullptr;
}

void ShmSegment::publish() noexcept {
  std::launder(static_cast<ShmHeader*>(base_))
      ->state.store(ShmHeader::kStateReady, std::memory_order_release);
  published_ = true;
}

const ShmHeader& ShmSegment::header() const noexcept {
  return *std::launder(static_cast<const ShmHeader*>(base_));
}

}  // namespace fsae::ipc
