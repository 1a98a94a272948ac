#include "rt/rt_thread.hpp"

#include <stdexcept>
#include <system_error>

namespace fsae::rt {
namespace {
// glibc carves a thread's static TLS out of its stack, and TSan keeps its (large) per-thread
// state there: without this margin a 512 KiB stack overflows during the prefault.
#if defined(__SANITIZE_THREAD__)
constexpr std::size_t kSanitizerStackExtraBytes = 8 * 1024 * 1024;
#else
constexpr std::size_t kSanitizerStackExtraBytes = 0;
#endif
}  // namespace

RtThread::RtThread(std::string name, const RtThreadConfig& config, std::size_t stack_bytes,
                   Body body)
    : name_(std::move(name)), config_(config), body_(std::move(body)) {
  // The prefault runs on this very stack: leave room for the set-up and the body's own frames.
  constexpr std::size_t kHeadroomBytes = 64 * 1024;
  if (config.prefault_stack_bytes + kHeadroomBytes > stack_bytes) {
    throw std::invalid_argument(
        "RtThread '" + name_ + "': stack prefault of " +
        std::to_string(config.prefault_stack_bytes / 1024) + " KiB needs a stack of at least " +
        std::to_string((config.prefault_stack_bytes + kHeadroomBytes) / 1024) + " KiB, got " +
        std::to_string(stack_bytes / 1024) + " KiB");
  }
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  if (const int rc = pthread_attr_setstacksize(&attr, stack_bytes + kSanitizerStackExtraBytes);
      rc != 0) {
    pthread_attr_destroy(&attr);
    throw std::system_error(rc, std::generic_category(),
                            "RtThread '" + name_ + "': stack size " + std::to_string(stack_bytes));
  }
  const int rc = pthread_create(&thread_, &attr, &RtThread::trampoline, this);
  pthread_attr_destroy(&attr);
  if (rc != 0) {
    throw std::system_error(rc, std::generic_category(), "RtThread '" + name_ + "': create");
  }
  joinable_ = true;
}

RtThread::~RtThread() {
  join();
}

void RtThread::join() {
  if (!joinable_) return;
  pthread_join(thread_, nullptr);
  joinable_ = false;
}

void* RtThread::trampoline(void* self) {
  auto* t = static_cast<RtThread*>(self);
  pthread_setname_np(pthread_self(), t->name_.substr(0, 15).c_str());
  const RtSetupReport report = setup_current_thread(t->config_);
  t->body_(report);
  return nullptr;
}

}  // namespace fsae::rt
