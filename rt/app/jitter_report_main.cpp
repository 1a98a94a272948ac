// fsae-jitter-report: pools the histogram files of alternated runs of our loop and of
// cyclictest at one rate, prints both distributions and the ratio ours/cyclictest, and writes
// the pooled histograms as plot data. Used by scripts/measure-jitter.

#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/cli.hpp"
#include "rt/histogram_file.hpp"

namespace {

using fsae::rt::LatencyHistogram;
using fsae::rt::LatencySummary;

struct ReportParams {
  int64_t bound_us;
  double target_p99_ratio;
};

const fsae::config::Section<ReportParams>& report_section() {
  using P = ReportParams;
  static const fsae::config::Section<P> section{
      "jitter_report",
      {
          fsae::config::integer("bound_us", &P::bound_us, "us", 100, 1000000, 20000,
                                "Histogram bound the runs were recorded with"),
          // The issue-2 target: our loop's p99 wake-up latency within 10 % of cyclictest's.
          fsae::config::real("target_p99_ratio", &P::target_p99_ratio, "", 0.1, 100.0, 1.1,
                             "Target for p99 ours/cyclictest"),
      }};
  return section;
}

LatencyHistogram pool(const std::vector<std::string>& files, std::uint32_t bound_us) {
  LatencyHistogram h(bound_us);
  for (const auto& f : files) fsae::rt::read_histogram_file(f, h);
  return h;
}

void print_row(double rate_hz, const char* source, const LatencySummary& s) {
  std::printf("%8.0f  %-12s %9llu %7.0f %7.0f %7.0f %7.0f %8.0f %8.0f %9llu\n", rate_hz, source,
              static_cast<unsigned long long>(s.count), s.min_us, s.p50_us, s.p99_us, s.p999_us,
              s.p9999_us, s.max_us, static_cast<unsigned long long>(s.overflows));
}

double ratio(double ours, double theirs) {
  // A 0 µs bucket on both sides is a tie; against 0 alone the ratio is undefined.
  if (theirs <= 0.0) return ours <= 0.0 ? 1.0 : -1.0;
  return ours / theirs;
}

nlohmann::json to_json(const LatencySummary& s) {
  return {{"cycles", s.count}, {"min", s.min_us},         {"p50", s.p50_us},
          {"p99", s.p99_us},   {"p999", s.p999_us},       {"p9999", s.p9999_us},
          {"max", s.max_us},   {"overflows", s.overflows}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Compare pooled wake-up latency histograms of fsae-control and cyclictest"};
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  double rate_hz = 0;
  bool header = false;
  std::vector<std::string> ours;
  std::vector<std::string> cyclictest;
  std::vector<std::string> ours_reports;
  std::string plot_data;
  std::string json_file;
  app.add_option("--rate-hz", rate_hz, "Loop rate of these runs (a label for the table)");
  app.add_option("--ours", ours, "Histogram files of fsae-control --loop-only runs");
  app.add_option("--cyclictest", cyclictest, "Histogram files of cyclictest runs");
  app.add_option("--ours-report", ours_reports,
                 "fsae-control --report-json files: their counters are summed and printed");
  app.add_option("--plot-data", plot_data, "Write 'bucket_us ours cyclictest' columns here");
  app.add_option("--json", json_file, "Append a JSON line with both summaries here");
  app.add_flag("--header", header, "Print the table header first");
  CLI11_PARSE(app, argc, argv);

  ReportParams params{};
  fsae::config::Loader loader;
  loader.bind(report_section(), params);
  try {
    if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-jitter-report: %s\n", e.what());
    return 2;
  }
  if (ours.empty() || cyclictest.empty()) {
    std::fprintf(stderr, "fsae-jitter-report: give histogram files with --ours and --cyclictest\n");
    return 2;
  }
  const auto bound_us = static_cast<std::uint32_t>(params.bound_us);
  const double target_ratio = params.target_p99_ratio;

  try {
    const LatencyHistogram a = pool(ours, bound_us);
    const LatencyHistogram b = pool(cyclictest, bound_us);
    const LatencySummary sa = a.summary();
    const LatencySummary sb = b.summary();
    if (header) {
      std::printf("%8s  %-12s %9s %7s %7s %7s %7s %8s %8s %9s\n", "rate_hz", "source", "cycles",
                  "min_us", "p50_us", "p99_us", "p99.9", "p99.99", "max_us", "overflows");
    }
    print_row(rate_hz, "fsae-control", sa);
    print_row(rate_hz, "cyclictest", sb);
    const double r99 = ratio(sa.p99_us, sb.p99_us);
    std::printf("%8.0f  %-12s %9s %7.2f %7.2f %7.2f %7.2f %8.2f %8.2f   p99 target <= %.2f: %s\n",
                rate_hz, "ratio", "", ratio(sa.min_us, sb.min_us), ratio(sa.p50_us, sb.p50_us), r99,
                ratio(sa.p999_us, sb.p999_us), ratio(sa.p9999_us, sb.p9999_us),
                ratio(sa.max_us, sb.max_us), target_ratio,
                (r99 >= 0 && r99 <= target_ratio) ? "met" : "NOT met");

    nlohmann::json counters = {{"deadline_misses", 0},
                               {"overruns", 0},
                               {"heap_calls_after_warmup", 0},
                               {"page_faults_after_warmup", 0}};
    for (const auto& f : ours_reports) {
      std::ifstream in(f);
      if (!in) throw std::runtime_error(f + ": cannot open");
      const nlohmann::json j = nlohmann::json::parse(in);
      for (auto& [key, total] : counters.items()) {
        // null means the run ended inside its warm-up: nothing was counted.
        if (j.contains(key) && !j[key].is_null())
          total = total.get<std::int64_t>() + j[key].get<std::int64_t>();
      }
    }
    if (!ours_reports.empty()) {
      std::printf(
          "%8.0f  fsae-control over %zu runs: %lld deadline misses, %lld overruns, "
          "%lld heap calls and %lld page faults after warm-up\n",
          rate_hz, ours_reports.size(),
          static_cast<long long>(counters["deadline_misses"].get<std::int64_t>()),
          static_cast<long long>(counters["overruns"].get<std::int64_t>()),
          static_cast<long long>(counters["heap_calls_after_warmup"].get<std::int64_t>()),
          static_cast<long long>(counters["page_faults_after_warmup"].get<std::int64_t>()));
    }

    if (!plot_data.empty()) {
      std::ofstream out(plot_data);
      out << "# bucket_us fsae_control_fraction cyclictest_fraction\n";
      const auto ba = a.buckets();
      const auto bb = b.buckets();
      // Every bucket up to the last used one: empty ones become gaps on the log axis instead
      // of steps joining distant buckets.
      std::size_t last = 0;
      for (std::size_t i = 0; i + 1 < ba.size(); ++i) {
        if (ba[i] != 0 || bb[i] != 0) last = i;
      }
      for (std::size_t i = 0; i <= last; ++i) {
        out << i << ' '
            << static_cast<double>(ba[i]) /
                   static_cast<double>(std::max<std::uint64_t>(a.count(), 1))
            << ' '
            << static_cast<double>(bb[i]) /
                   static_cast<double>(std::max<std::uint64_t>(b.count(), 1))
            << '\n';
      }
    }
    if (!json_file.empty()) {
      std::ofstream out(json_file, std::ios::app);
      out << nlohmann::json{{"rate_hz", rate_hz},
                            {"fsae_control_us", to_json(sa)},
                            {"cyclictest_us", to_json(sb)},
                            {"p99_ratio", r99},
                            {"fsae_control_counters", counters},
                            {"p99_target_met", r99 >= 0 && r99 <= target_ratio}}
                 .dump()
          << '\n';
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-jitter-report: %s\n", e.what());
    return 1;
  }
  return 0;
}
