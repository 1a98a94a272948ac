#include "car/app/ctl_tool.hpp"

#include <memory>
#include <ostream>

#include "car/app/ctl_words.hpp"
#include "car/client/control_client.hpp"
#include "car/client/state_json.hpp"
#include "control/map/map_file.hpp"
#include "ipc/shm_segment.hpp"
#include "rt/clock.hpp"

namespace fsae::car {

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
    client::ControlClient car(o.control_shm_name, o.lock_file);
    msg::VehicleState state{};
    const bool have_state = car.try_read_state(state);
    if (req.action == CtlAction::status) {
      if (!have_state && car.state_never_written()) {
        err << "fsae-control ctl: no car: " << o.control_shm_name << " holds no state yet\n";
        return 2;
      }
      if (!have_state) {
        // A writer killed between the two sequence stores leaves the cell odd for good: the
        // store never finished, so there is no consistent state, and no car writing one.
        err << "fsae-control ctl: no car: its state is unreadable (a store never finished: "
               "its writer stopped mid-store; is fsae-control running?)\n";
        return 2;
      }
      const std::int64_t now_ns = rt::monotonic_now_ns();
      out << client::vehicle_state_json(state, now_ns).dump() << "\n";
      // The state is stored every cycle: one second without a store is a car that is gone.
      if (now_ns - state.stamp_ns > rt::kNsPerSec) {
        err << "fsae-control ctl: no car: its state is "
            << static_cast<double>(now_ns - state.stamp_ns) * 1e-9
            << " s old (is fsae-control running?)\n";
        return 2;
      }
      return 0;
    }
    const client::CommandOutcome r = map ? car.load_map_blocking(*map, o.reply_timeout_s)
                                         : car.send_blocking(req.command, o.reply_timeout_s);
    if (r.kind == client::CommandOutcome::Kind::ring_full) {
      err << "fsae-control ctl: the car's command ring is full (is its loop running?)\n";
      return 2;
    }
    if (r.kind == client::CommandOutcome::Kind::timed_out) {
      err << "fsae-control ctl: no car answered within " << o.reply_timeout_s << " s\n";
      return 2;
    }
    out << (r.accepted() ? "accepted" : "refused") << " (" << msg::to_string(r.refusal())
        << "), mode " << msg::to_string(static_cast<msg::CarMode>(r.reply.mode)) << ": " << r.text()
        << "\n";
    return r.accepted() ? 0 : 1;
  } catch (const ipc::ShmError& e) {
    err << "fsae-control ctl: no car: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    err << "fsae-control ctl: " << e.what() << "\n";
    return 2;
  }
}

}  // namespace fsae::car
