#include "car/app/ctl_tool.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>
#include <ostream>
#include <thread>

#include "car/app/ctl_words.hpp"
#include "control/map/map_file.hpp"
#include "ipc/shm_segment.hpp"
#include "msg/control_segment.hpp"
#include "rt/clock.hpp"

namespace fsae::car {
namespace {

constexpr const char* kHealth[] = {"absent", "starting", "streaming", "stale", "lost"};
constexpr const char* kDevices[] = {"gps", "imu", "lidar", "lowlevel"};

nlohmann::ordered_json state_json(const msg::VehicleState& s, std::int64_t now_ns) {
  nlohmann::ordered_json health = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < msg::kDeviceCount; ++i) {
    const std::uint8_t h = s.device_health[i];
    health[kDevices[i]] = h < std::size(kHealth) ? kHealth[h] : "?";
  }
  return {{"cycle", s.cycle},
          {"age_s", static_cast<double>(now_ns - s.stamp_ns) * 1e-9},
          {"car_mode", msg::to_string(static_cast<msg::CarMode>(s.car_mode))},
          {"east_m", s.east_m},
          {"north_m", s.north_m},
          {"lat_deg", s.lat_deg},
          {"lon_deg", s.lon_deg},
          {"heading_rad", s.heading_rad},
          {"speed_mps", s.speed_mps},
          {"pos_sigma_m", s.pos_sigma_m},
          {"estimate_stale", s.estimate_stale != 0},
          {"cross_track_m", s.cross_track_m},
          {"steering", s.steering},
          {"throttle", s.throttle},
          {"brake", s.brake},
          {"watchdog_state", s.watchdog_state},
          {"driving_allowed", s.driving_allowed != 0},
          {"emergency_reasons", s.emergency_reasons},
          {"laps", s.laps},
          {"waypoints", s.waypoints},
          {"map_generation", s.map_generation},
          {"device_health", health},
          {"compute_ns", s.compute_ns},
          {"deadline_misses", s.deadline_misses}};
}

// The ring's one producer: held for the whole invocation. Bounded wait for another ctl.
class CtlLock {
 public:
  CtlLock(const std::string& path, double wait_s) {
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
    if (fd_ < 0) throw std::runtime_error(path + ": cannot open the ctl lock file");
    const std::int64_t deadline = rt::monotonic_now_ns() + std::llround(wait_s * 1e9);
    while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      if (rt::monotonic_now_ns() > deadline) {
        throw std::runtime_error(path + ": another fsae-control ctl holds the command ring");
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }
  ~CtlLock() { ::close(fd_); }  // closing releases the flock
  CtlLock(const CtlLock&) = delete;
  CtlLock& operator=(const CtlLock&) = delete;

  // The seq after the last one sent through this lock file.
  std::uint32_t next_seq() {
    char buf[32] = {};
    const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
    const unsigned long last = n > 0 ? std::strtoul(buf, nullptr, 10) : 0;
    const auto next = static_cast<std::uint32_t>(last + 1);
    const std::string text = std::to_string(next) + "\n";
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, text.data(), text.size(), 0) < 0) {
      throw std::runtime_error("cannot update the ctl lock file");
    }
    return next;
  }

 private:
  int fd_ = -1;
};

std::string default_lock_file(const std::string& shm_name) {
  std::string base = shm_name;
  for (char& c : base) c = c == '/' ? '_' : c;
  return (std::filesystem::temp_directory_path() / ("fsae-ctl" + base + ".lock")).string();
}

}  // namespace

int run_ctl_blocking(const CtlOptions& o, std::span<const std::string> words, std::ostream& out,
                     std::ostream& err) {
  const CtlParse parsed = parse_ctl_words(words);
  if (!parsed.ok) {
    err << "fsae-control ctl: " << parsed.error << "\n";
    return 2;
  }
  CtlRequest req = parsed.request;
  // A map is read and validated before anything touches the car.
  std::unique_ptr<msg::Map> map;
  if (req.action == CtlAction::load_map) {
    map = std::make_unique<msg::Map>();
    const control::map::Status st = control::map::load_map_file_blocking(req.map_file, *map);
    if (!st.ok()) {
      err << "fsae-control ctl: load-map refused: " << req.map_file << ": " << st.error << "\n";
      return 1;
    }
  }
  try {
    auto shm = ipc::ShmObject<msg::ControlShm>::attach(o.control_shm_name);
    msg::VehicleState state{};
    const bool have_state = shm->state.try_load(state) && !shm->state.never_written();
    if (req.action == CtlAction::status) {
      if (!have_state) {
        err << "fsae-control ctl: no car: " << o.control_shm_name << " holds no state yet\n";
        return 2;
      }
      const std::int64_t now_ns = rt::monotonic_now_ns();
      out << state_json(state, now_ns).dump() << "\n";
      // The state is stored every cycle: one second without a store is a car that is gone.
      if (now_ns - state.stamp_ns > rt::kNsPerSec) {
        err << "fsae-control ctl: no car: its state is "
            << static_cast<double>(now_ns - state.stamp_ns) * 1e-9
            << " s old (is fsae-control running?)\n";
        return 2;
      }
      return 0;
    }
    CtlLock lock(o.lock_file.empty() ? default_lock_file(o.control_shm_name) : o.lock_file,
                 o.reply_timeout_s);
    msg::OperatorCommand& c = req.command;
    c.seq = lock.next_seq();
    if (map) {
      // The car drives generation g from slot g % 2 (the sender alternates), so g + 1 goes
      // into the other slot, which the car is not reading.
      c.map_generation = state.map_generation + 1;
      c.map_slot = c.map_generation % 2;
      shm->map_slots[c.map_slot] = *map;
    }
    // Replies to earlier invocations that gave up waiting are still in the ring: skip them.
    msg::OperatorReply reply{};
    while (shm->replies.try_pop(reply)) {
    }
    c.sent_ns = rt::monotonic_now_ns();
    if (!shm->commands.try_push(c)) {
      err << "fsae-control ctl: the car's command ring is full (is its loop running?)\n";
      return 2;
    }
    const std::int64_t deadline = c.sent_ns + std::llround(o.reply_timeout_s * 1e9);
    while (rt::monotonic_now_ns() < deadline) {
      while (shm->replies.try_pop(reply)) {
        if (reply.seq != c.seq) continue;
        reply.text[msg::OperatorReply::kTextBytes - 1] = '\0';
        const auto refusal = static_cast<msg::Refusal>(reply.refusal);
        out << (refusal == msg::Refusal::accepted ? "accepted" : "refused") << " ("
            << msg::to_string(refusal) << "), mode "
            << msg::to_string(static_cast<msg::CarMode>(reply.mode)) << ": " << reply.text << "\n";
        return refusal == msg::Refusal::accepted ? 0 : 1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    err << "fsae-control ctl: no car answered within " << o.reply_timeout_s << " s\n";
    return 2;
  } catch (const ipc::ShmError& e) {
    err << "fsae-control ctl: no car: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "fsae-control ctl: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace fsae::car
