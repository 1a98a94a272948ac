#include "operator/car_link.hpp"

#include <algorithm>

#include "car/client/state_json.hpp"
#include "rt/clock.hpp"

namespace fsae::op {
namespace cc = car::client;
namespace {

// control stores its state every cycle (100 Hz): a second without a store is a car that is
// gone, or one that restarted into a new segment.
constexpr std::int64_t kStaleNs = 1'000'000'000;
// Reattaching costs system calls: at most twice a second, whatever the request rate.
constexpr std::int64_t kRetryNs = 500'000'000;

}  // namespace

CarLink::CarLink(std::string control_shm_name, std::string safety_shm_name,
                 double command_timeout_s)
    : control_shm_name_(std::move(control_shm_name)),
      safety_shm_name_(std::move(safety_shm_name)),
      command_timeout_s_(command_timeout_s) {}

namespace {

// Keeps `client` while its cell's stamp ages less than kStaleNs; otherwise (none yet, or a
// restarted writer's new segment) attaches again, at most every kRetryNs. `stamp_of` reads the
// cell's stamp into its argument and says whether it could.
template <class Client, class StampOf>
void keep_fresh(std::shared_ptr<Client>& client, const std::string& name, std::int64_t now_ns,
                std::int64_t& retry_ns, StampOf stamp_of) {
  std::int64_t stamp_ns = 0;
  if (client && stamp_of(*client, stamp_ns) && now_ns - stamp_ns <= kStaleNs) return;
  if (now_ns < retry_ns) return;
  retry_ns = now_ns + kRetryNs;
  try {
    client = std::make_shared<Client>(name);
  } catch (const ipc::ShmError&) {
    // Keep a stale mapping rather than none: its last values are still worth showing.
  }
}

}  // namespace

std::shared_ptr<cc::ControlClient> CarLink::control(std::int64_t now_ns) {
  std::lock_guard lock(mutex_);
  keep_fresh(control_, control_shm_name_, now_ns, control_retry_ns_,
             [](const cc::ControlClient& c, std::int64_t& stamp_ns) {
               msg::VehicleState s{};
               if (!c.try_read_state(s)) return false;
               stamp_ns = s.stamp_ns;
               return true;
             });
  return control_;
}

std::shared_ptr<cc::SafetyClient> CarLink::safety(std::int64_t now_ns) {
  if (safety_shm_name_.empty()) return nullptr;
  std::lock_guard lock(mutex_);
  keep_fresh(safety_, safety_shm_name_, now_ns, safety_retry_ns_,
             [](const cc::SafetyClient& c, std::int64_t& stamp_ns) {
               msg::WatchdogStatus w{};
               if (!c.try_read_status(w)) return false;
               stamp_ns = w.stamp_ns;
               return true;
             });
  return safety_;
}

bool CarLink::try_read_state(msg::VehicleState& out, std::int64_t now_ns) {
  const auto c = control(now_ns);
  return c && c->try_read_state(out);
}

nlohmann::ordered_json CarLink::new_scan_json(std::uint64_t& after, std::int64_t now_ns) {
  const auto c = control(now_ns);
  // Called from the publisher thread only, so scan_ is not shared.
  if (!c || !c->try_read_scan(*scan_) || scan_->scans == after) return nullptr;
  after = scan_->scans;
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  const std::uint32_t n = std::min(scan_->count, msg::ScanSnapshot::kMaxPoints);
  for (std::uint32_t i = 0; i < n; ++i) points.push_back({scan_->east_m[i], scan_->north_m[i]});
  return {{"stamp_ns", scan_->stamp_ns},         {"scans", scan_->scans},
          {"total_points", scan_->total_points}, {"points", points},
          {"left_edge_m", scan_->left_edge_m},   {"right_edge_m", scan_->right_edge_m}};
}

nlohmann::ordered_json CarLink::state_json(std::int64_t now_ns, std::int64_t* stamp_ns) {
  nlohmann::ordered_json j = {
      {"vehicle", nullptr}, {"watchdog", nullptr}, {"control_alive", false}, {"age_s", nullptr}};
  msg::VehicleState s{};
  if (stamp_ns) *stamp_ns = 0;
  if (try_read_state(s, now_ns)) {
    j["vehicle"] = cc::vehicle_state_json(s, now_ns);
    j["control_alive"] = now_ns - s.stamp_ns <= kStaleNs;
    j["age_s"] = static_cast<double>(now_ns - s.stamp_ns) * 1e-9;
    if (stamp_ns) *stamp_ns = s.stamp_ns;
  }
  msg::WatchdogStatus w{};
  if (const auto sc = safety(now_ns); sc && sc->try_read_status(w)) {
    j["watchdog"] = cc::watchdog_status_json(w, now_ns);
  }
  return j;
}

Answer CarLink::answer(const cc::CommandOutcome& r) const {
  using K = cc::CommandOutcome::Kind;
  if (r.kind == K::ring_full) {
    return {503, {{"error", "fsae-control's command ring is full (is its loop running?)"}}};
  }
  if (r.kind == K::timed_out) {
    return {503,
            {{"error",
              "fsae-control did not answer within " + std::to_string(command_timeout_s_) + " s"}}};
  }
  if (!r.accepted()) {
    return {409,
            {{"error", std::string(msg::to_string(r.refusal())) + ": " + r.text()},
             {"refusal", msg::to_string(r.refusal())}}};
  }
  return {200,
          {{"accepted", true},
           {"reply", r.text()},
           {"mode", msg::to_string(static_cast<msg::CarMode>(r.reply.mode))}}};
}

Answer CarLink::command_blocking(const msg::OperatorCommand& c) {
  const auto client = control(rt::monotonic_now_ns());
  if (!client) return {503, {{"error", "fsae-control is not running"}}};
  try {
    return answer(client->send_blocking(c, command_timeout_s_));
  } catch (const std::exception& e) {
    return {503, {{"error", e.what()}}};
  }
}

Answer CarLink::manual_drive_blocking(float steering, float throttle, float brake) {
  msg::OperatorCommand c{};
  c.kind = static_cast<std::uint8_t>(msg::OperatorCommandKind::manual_drive);
  c.steering = steering;
  c.throttle = throttle;
  c.brake = brake;
  return command_blocking(c);
}

Answer CarLink::load_map_blocking(const msg::Map& m) {
  const auto client = control(rt::monotonic_now_ns());
  if (!client) return {503, {{"error", "fsae-control is not running"}}};
  try {
    return answer(client->load_map_blocking(m, command_timeout_s_));
  } catch (const std::exception& e) {
    return {503, {{"error", e.what()}}};
  }
}

}  // namespace fsae::op
