#include "rt/readiness/readiness.hpp"

#include <nlohmann/json.hpp>
#include <system_error>

#include "rt/readiness/items.hpp"
#include "rt/readiness/parse.hpp"
#include "rt/readiness/snapshot.hpp"

namespace fsae::rt {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) readiness::append_listed(out, n);
  return out;
}

const char* status_word(ItemStatus status) {
  switch (status) {
    case ItemStatus::ok:
      return "ok  ";
    case ItemStatus::warn:
      return "warn";
    case ItemStatus::fail:
      return "FAIL";
  }
  return "FAIL";
}

std::vector<std::string> names_with(const ReadinessReport& report, ItemStatus status) {
  std::vector<std::string> names;
  for (const auto& item : report.items) {
    if (item.status == status) names.push_back(item.name);
  }
  return names;
}

}  // namespace

bool ReadinessReport::ready() const noexcept {
  for (const auto& item : items) {
    if (!item.ok()) return false;
  }
  return true;
}

std::vector<std::string> ReadinessReport::failed_names() const {
  return names_with(*this, ItemStatus::fail);
}

std::vector<std::string> ReadinessReport::warning_names() const {
  return names_with(*this, ItemStatus::warn);
}

ReadinessReport check_readiness(const ReadinessInputs& in) {
  using namespace readiness;
  const SystemSnapshot s = read_snapshot(in);
  ReadinessReport r;
  r.items = {preempt_rt_item(s),
             isolated_cpus_item(s, in.loop_cpu),
             nohz_full_item(s, in.loop_cpu),
             rcu_nocbs_item(s, in.loop_cpu),
             irq_affinity_item(s, in.loop_cpu),
             governor_item(s),
             smt_item(s, in.loop_cpu),
             thp_item(s),
             swap_item(s),
             sched_rt_runtime_item(s),
             rtprio_item(s, in.loop_priority),
             memlock_item(s, in.lock_memory)};
  for (const SerialFiles& f : s.serials) r.items.push_back(latency_timer_item(f));
  r.items.push_back(clocksource_item(s));
  return r;
}

std::string tty_name_of(const std::string& device_path) {
  std::error_code ec;
  std::filesystem::path path = std::filesystem::canonical(device_path, ec);
  if (ec) path = device_path;
  const std::string text = path.lexically_normal().string();
  if (text.rfind("/dev/", 0) == 0) return text.substr(5);
  return path.filename().string();
}

std::string verdict_line(const ReadinessReport& report) {
  const auto failed = report.failed_names();
  const auto warnings = report.warning_names();
  std::string line = "RT readiness: ";
  line += failed.empty() ? "ready" : "not ready (failed: " + joined(failed);
  if (!warnings.empty())
    line += (failed.empty() ? " (warnings: " : "; warnings: ") + joined(warnings);
  if (!failed.empty() || !warnings.empty()) line += ")";
  return line;
}

std::string format_report_text(const ReadinessReport& report) {
  std::string out;
  for (const auto& item : report.items) {
    out += std::string(status_word(item.status)) + " " + item.name + ": " + item.detail + "\n";
    if (!item.fix.empty()) out += "     fix: " + item.fix + "\n";
  }
  const auto failed = report.failed_names();
  out += failed.empty() ? std::string("verdict: ready")
                        : "verdict: not ready (failed: " + joined(failed) + ")";
  const auto warnings = report.warning_names();
  if (!warnings.empty()) out += "; warnings, not failing it: " + joined(warnings);
  return out + "\n";
}

std::string format_report_json(const ReadinessReport& report) {
  nlohmann::ordered_json items = nlohmann::ordered_json::array();
  for (const auto& item : report.items) {
    items.push_back(
        {{"name", item.name}, {"ok", item.ok()}, {"detail", item.detail}, {"fix", item.fix}});
  }
  const nlohmann::ordered_json j = {{"verdict", report.ready() ? "ready" : "not_ready"},
                                    {"items", items}};
  return j.dump();
}

}  // namespace fsae::rt
