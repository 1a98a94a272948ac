// Mission::loop_figures: the loop's jitter against cyclictest (both histograms read by the same
// code, rt/histogram_file.hpp, as scripts/measure-jitter does), and fsae-control's own report.
#include <fstream>
#include <nlohmann/json.hpp>

#include "rt/histogram_file.hpp"
#include "rt/latency_histogram.hpp"
#include "tests/mission/mission.hpp"

namespace fsae::mission {
namespace {

constexpr std::uint32_t kHistogramBoundUs = 20000;  // cyclictest -h 20000, as measure-jitter

double p99_of(const std::string& path) {
  rt::LatencyHistogram h(kHistogramBoundUs);
  rt::read_histogram_file(path, h);
  return h.percentile_us(0.99);
}

// A number from the report, NAN when absent or null.
double number_at(const nlohmann::json& j, const nlohmann::json::json_pointer& p) {
  if (!j.contains(p) || !j.at(p).is_number()) return NAN;
  return j.at(p).get<double>();
}

}  // namespace

void Mission::loop_figures(const std::string& cyclictest_hist, const std::string& control_report,
                           const std::string& control_hist) {
  LoopFigures& l = report_.loop;
  l.job = rig_.control_is_whole_job() ? "whole job" : "loop-only";
  if (!rig_.control_is_whole_job()) {
    missing("loop figures with the whole job",
            "fsae-control ran --loop-only (no devices, no step)");
  }
  try {
    l.cyclictest_p99_us = p99_of(cyclictest_hist);
  } catch (const std::exception& e) {
    missing("cyclictest in the same run", e.what());
  }
  std::string no_histogram;
  try {
    l.wake_p99_us = p99_of(control_hist);
  } catch (const std::exception& e) {
    no_histogram = e.what();
  }
  nlohmann::json r;
  try {
    std::ifstream in(control_report);
    if (!in) throw std::runtime_error(control_report + ": missing");
    r = nlohmann::json::parse(in);
  } catch (const std::exception& e) {
    return missing("fsae-control's report", e.what());
  }
  using P = nlohmann::json::json_pointer;
  // Without the histogram file, the report's own p99: the same LatencyHistogram percentile.
  if (std::isnan(l.wake_p99_us)) l.wake_p99_us = number_at(r, P("/wake_latency_us/p99"));
  if (std::isnan(l.wake_p99_us)) missing("fsae-control's wake-up latency", no_histogram);
  l.period_us = 1e6 / number_at(r, P("/rate_hz"));
  l.compute_p99_us = number_at(r, P("/compute_us/p99"));
  l.deadline_misses = number_at(r, P("/deadline_misses"));
  l.heap_calls = number_at(r, P("/heap_calls_after_warmup"));
  l.page_faults = number_at(r, P("/page_faults_after_warmup"));
  const auto latency = [&](const char* name, Percentiles& out) {
    const std::string base = std::string("/latency_us/") + name;
    out.p50 = number_at(r, P(base + "/p50"));
    out.p99 = number_at(r, P(base + "/p99"));
    out.max = number_at(r, P(base + "/max"));
    if (std::isnan(out.p99)) {
      missing(std::string("latency ") + name,
              "fsae-control's report has no latency_us." + std::string(name) + " (" + l.job + ")");
    }
  };
  latency("release_to_write", l.release_to_write);
  latency("imu_to_write", l.imu_to_write);
}

}  // namespace fsae::mission
