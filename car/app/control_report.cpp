// The whole job's exit report (control_job.hpp): the loop's figures as --loop-only reports
// them, then per device what its reader counted, the rings' drops, the writer and latencies.
#include "car/app/control_job.hpp"
#include "car/app/loop_only_job.hpp"

namespace fsae::car {
namespace {

nlohmann::ordered_json percentiles(const rt::LatencySummary& s) {
  return {{"count", s.count}, {"p50", s.p50_us}, {"p99", s.p99_us}, {"max", s.max_us}};
}

}  // namespace

nlohmann::ordered_json to_report_json(const JobResult& r) {
  nlohmann::ordered_json j = to_report_json(r.loop);
  nlohmann::ordered_json devices = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < r.devices.size(); ++i) {
    const DeviceReport& d = r.devices[i];
    devices[d.name] = {{"messages", d.status.parser.frames},
                       {"checksum_errors", d.status.parser.checksum_errors},
                       {"malformed", d.status.parser.malformed},
                       {"resyncs", d.status.parser.resyncs},
                       {"bytes_rx", d.status.link.bytes_rx},
                       {"reconnects", d.status.link.reconnects},
                       {"disconnects", d.status.link.disconnects},
                       {"reader_ring_drops", d.status.link.ring_drops},
                       {"ring_drops", r.ring_drops[i]},
                       {"startups_rerun", d.restarts}};
  }
  j["devices"] = devices;
  j["ring_drops"] = {{"lidar_objects", r.ring_drops[msg::kDeviceCount]},
                     {"lowlevel_errors", r.ring_drops[msg::kDeviceCount + 1]}};
  j["writer"] = {{"frames_sent", r.writer.frames_sent},
                 {"commands_seen", r.writer.commands_seen},
                 {"stale", r.writer.stale_cycles},
                 {"rejected", r.writer.rejected},
                 {"write_failures", r.writer.write_failures}};
  j["latency_us"] = {{"release_to_write", percentiles(r.release_to_write)},
                     {"imu_to_write", percentiles(r.imu_to_write)},
                     {"gps_to_write", percentiles(r.gps_to_write)}};
  j["operator"] = {{"commands", r.operator_commands},
                   {"replies_dropped", r.replies_dropped},
                   {"maps_offered", r.maps_offered},
                   {"maps_saved", r.maps_saved}};
  j["watchdog_attachments"] = r.watchdog_attachments;
  return j;
}

}  // namespace fsae::car
