// fsae-bench-ring: SpscRing against boost::lockfree::spsc_queue, same harness for both.
//
//   fsae-bench-ring [--quick] [--rounds N] [--json FILE] [--cpus P,C]
//       two-thread throughput and round-trip latency for 8- and 64-byte payloads; rounds
//       alternate ours/boost/ours/boost so drift on a shared machine hits both alike.
//   fsae-bench-ring --ops N --queue ours|boost --payload 8|64 [--batch B]
//       N single-thread push+pop pairs, for instruction counts (scripts/bench-ring runs this
//       under callgrind).
// Targets from the issue are printed next to the figures, never asserted: this VM is shared
// and not isolated (research/realtime.md §1.3), so the figures are indicative only.

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/cli.hpp"
#include "ring_harness.hpp"

namespace fsae::bench {
namespace {

// The measured workload, declared once like every other parameter (--config, --print-config,
// --set bench_ring.KEY=VALUE); the run-mode flags below stay command-line only.
struct Workload {
  int rounds;
  int64_t items;
  int64_t trips;
};

const fsae::config::Section<Workload>& workload_section() {
  using W = Workload;
  static const fsae::config::Section<W> section{
      "bench_ring",
      {
          fsae::config::integer("rounds", &W::rounds, "", 1, 100, 7, "Rounds of ours/boost pairs"),
          fsae::config::integer("items", &W::items, "items", 1, 1'000'000'000, 20'000'000,
                                "8-byte items per throughput run (64-byte runs use a quarter)"),
          fsae::config::integer("trips", &W::trips, "trips", 1, 1'000'000'000, 1'000'000,
                                "Round trips per latency run"),
      }};
  return section;
}

struct Options {
  bool quick = false;
  int rounds = 0;
  std::uint64_t items = 0;
  std::uint64_t trips = 0;
  std::string json_path;
  std::vector<int> cpus{0, 1};
  std::uint64_t ops = 0;
  std::uint64_t batch = 1;
  std::string queue = "ours";
  int payload = 8;
};

struct Spread {
  double median = 0;
  double min = 0;
  double max = 0;
};

Spread spread_of(std::vector<double> values) {
  if (values.empty()) {
    return {};
  }
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  const double median = n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
  return {median, values.front(), values.back()};
}

nlohmann::json to_json(const Spread& s, const std::vector<double>& runs) {
  return {{"median", s.median}, {"min", s.min}, {"max", s.max}, {"runs", runs}};
}

struct PayloadResult {
  std::vector<double> ours_mops, boost_mops;              // small ring
  std::vector<double> ours_large_mops, boost_large_mops;  // large ring
  std::vector<double> ours_rtt_ns, boost_rtt_ns;
  bool all_ok = true;
  bool all_pinned = true;
};

// 64-byte items move 8x the bytes, so their throughput runs use a quarter of the items to keep
// a full run near a minute on the dev VM.
template <typename T>
std::uint64_t items_for(const Options& opt) {
  return sizeof(T) > 8 ? opt.items / 4 : opt.items;
}

template <typename T>
PayloadResult run_payload(const Options& opt, const RunConfig& config) {
  using OursLarge = OursQueue<T, kLargeRing>;
  using BoostLarge = BoostQueue<T, kLargeRing>;
  const std::uint64_t items = items_for<T>(opt);
  PayloadResult r;
  // A round's pair is kept only when both runs succeeded, so ours[i] and boost[i] always ran
  // back to back and their ratio is a paired comparison.
  auto keep = [&](std::vector<double>& ours, std::vector<double>& boost, const Measurement& o,
                  const Measurement& b) {
    r.all_ok = r.all_ok && o.ok && b.ok;
    r.all_pinned = r.all_pinned && o.pinned && b.pinned;
    if (o.ok && b.ok) {
      ours.push_back(o.value);
      boost.push_back(b.value);
    }
  };
  // One untimed warm-up of each, so page faults and frequency ramp-up are not in round 1.
  (void)measure_throughput<OursQueue<T>, T>(items / 10, config);
  (void)measure_throughput<BoostQueue<T>, T>(items / 10, config);
  // Alternate ours/boost within every round so drift on a shared machine hits both alike.
  for (int round = 0; round < opt.rounds; ++round) {
    const Measurement ours = measure_throughput<OursQueue<T>, T>(items, config);
    keep(r.ours_mops, r.boost_mops, ours, measure_throughput<BoostQueue<T>, T>(items, config));
    const Measurement ours_large = measure_throughput<OursLarge, T>(items, config);
    keep(r.ours_large_mops, r.boost_large_mops, ours_large,
         measure_throughput<BoostLarge, T>(items, config));
    const Measurement ours_rtt = measure_round_trip<OursQueue<T>, T>(opt.trips, config);
    keep(r.ours_rtt_ns, r.boost_rtt_ns, ours_rtt,
         measure_round_trip<BoostQueue<T>, T>(opt.trips, config));
    std::fprintf(stderr, "  payload %zu B round %d/%d done\n", sizeof(T), round + 1, opt.rounds);
  }
  return r;
}

double ratio(double ours, double boost) {
  return boost > 0 ? ours / boost : 0.0;
}

// Ratios of the runs that ran back to back. This VM's speed changes in phases (round trips of
// both queues jump from about 150 ns to 500-1000 ns for several rounds while the host moves
// its vCPUs), so the medians of the two queues can come from different phases; the ratio of
// each round's pair cannot.
std::vector<double> paired_ratios(const std::vector<double>& ours,
                                  const std::vector<double>& boost) {
  std::vector<double> ratios;
  for (std::size_t i = 0; i < ours.size() && i < boost.size(); ++i) {
    ratios.push_back(ratio(ours[i], boost[i]));
  }
  return ratios;
}

void print_row(const char* what, const std::vector<double>& ours_runs,
               const std::vector<double>& boost_runs, const char* unit, const char* target) {
  const Spread ours = spread_of(ours_runs), boost = spread_of(boost_runs);
  const Spread paired = spread_of(paired_ratios(ours_runs, boost_runs));
  std::printf(
      "  %-16s ours %8.1f [%7.1f..%7.1f]  boost %8.1f [%7.1f..%7.1f] %-6s ratio %.2f "
      "[%.2f..%.2f]  %s\n",
      what, ours.median, ours.min, ours.max, boost.median, boost.min, boost.max, unit,
      paired.median, paired.min, paired.max, target);
}

int run_comparison(const Options& opt) {
  const RunConfig config{opt.cpus.at(0), opt.cpus.at(1), std::chrono::milliseconds(30000)};
  std::fprintf(stderr,
               "fsae-bench-ring: rings of %zu and %zu slots, %d rounds, %llu items per "
               "throughput run (a quarter for 64-byte items), %llu round trips per latency run "
               "(%zu-slot rings), CPUs %d and %d, SCHED_OTHER\n",
               kSmallRing, kLargeRing, opt.rounds, static_cast<unsigned long long>(opt.items),
               static_cast<unsigned long long>(opt.trips), kSmallRing, config.producer_cpu,
               config.consumer_cpu);
  nlohmann::json json = {{"capacity", kSmallRing},
                         {"large_capacity", kLargeRing},
                         {"rounds", opt.rounds},
                         {"items", opt.items},
                         {"trips", opt.trips},
                         {"cpus", opt.cpus},
                         {"hardware_concurrency", std::thread::hardware_concurrency()}};
  bool ok = true;
  std::printf(
      "median [min..max] over %d rounds; ratio = median [min..max] of each round's ours / boost\n",
      opt.rounds);
  auto pair_json = [](const std::vector<double>& ours, const std::vector<double>& boost) {
    const std::vector<double> ratios = paired_ratios(ours, boost);
    return nlohmann::json{{"ours", to_json(spread_of(ours), ours)},
                          {"boost", to_json(spread_of(boost), boost)},
                          {"ratio", spread_of(ratios).median},
                          {"paired_ratio", to_json(spread_of(ratios), ratios)}};
  };
  auto report = [&](const char* key, const PayloadResult& r) {
    std::printf("payload %s bytes%s\n", key, r.all_pinned ? "" : " (WARNING: pinning failed)");
    print_row("throughput 4096", r.ours_mops, r.boost_mops, "Mops/s", "(target >= 1.50)");
    print_row("throughput 2^20", r.ours_large_mops, r.boost_large_mops, "Mops/s",
              "(target >= 1.50)");
    print_row("round trip", r.ours_rtt_ns, r.boost_rtt_ns, "ns", "(target <= 1.00)");
    json["payloads"][key] = {
        {"throughput_mops", pair_json(r.ours_mops, r.boost_mops)},
        {"throughput_large_mops", pair_json(r.ours_large_mops, r.boost_large_mops)},
        {"rtt_ns", pair_json(r.ours_rtt_ns, r.boost_rtt_ns)},
        {"all_runs_ok", r.all_ok},
        {"pinned", r.all_pinned}};
    if (!r.all_ok) {
      std::fprintf(stderr, "fsae-bench-ring: some %s-byte runs failed or timed out\n", key);
      ok = false;
    }
  };
  report("8", run_payload<Payload8>(opt, config));
  report("64", run_payload<Payload64>(opt, config));
  if (!opt.json_path.empty()) {
    std::ofstream out(opt.json_path);
    out << json.dump(2) << "\n";
    if (!out) {
      std::fprintf(stderr, "fsae-bench-ring: cannot write %s\n", opt.json_path.c_str());
      return 1;
    }
  }
  return ok ? 0 : 1;
}

int run_ops(const Options& opt) {
  std::uint64_t sum = 0;
  const bool ours = opt.queue == "ours";
  if (opt.payload == 8) {
    sum = ours ? run_single_thread_ops<OursQueue<Payload8>, Payload8>(opt.ops, opt.batch)
               : run_single_thread_ops<BoostQueue<Payload8>, Payload8>(opt.ops, opt.batch);
  } else {
    sum = ours ? run_single_thread_ops<OursQueue<Payload64>, Payload64>(opt.ops, opt.batch)
               : run_single_thread_ops<BoostQueue<Payload64>, Payload64>(opt.ops, opt.batch);
  }
  // The expected sum 0 + 1 + ... + (N-1) doubles as a correctness check.
  const std::uint64_t expected = opt.ops == 0 ? 0 : opt.ops * (opt.ops - 1) / 2;
  std::printf("queue %s payload %d ops %llu batch %llu checksum %llu\n", opt.queue.c_str(),
              opt.payload, static_cast<unsigned long long>(opt.ops),
              static_cast<unsigned long long>(opt.batch), static_cast<unsigned long long>(sum));
  return sum == expected ? 0 : 1;
}

}  // namespace
}  // namespace fsae::bench

int main(int argc, char** argv) {
  fsae::bench::Options opt;
  CLI::App app{"SpscRing vs boost::lockfree::spsc_queue (same harness)"};
  fsae::config::CliOptions config_options;
  fsae::config::add_config_options(app, config_options);
  std::string rounds, items, trips;
  app.add_flag("--quick", opt.quick, "short run: 3 rounds, 2M items, 100k round trips");
  app.add_option("--rounds", rounds, "Same as --set bench_ring.rounds=N");
  app.add_option("--items", items, "Same as --set bench_ring.items=N");
  app.add_option("--trips", trips, "Same as --set bench_ring.trips=N");
  app.add_option("--json", opt.json_path, "also write the results as JSON to this file");
  app.add_option("--cpus", opt.cpus, "producer,consumer CPUs")->delimiter(',')->expected(2);
  auto* ops = app.add_option("--ops", opt.ops, "single-thread mode: N push+pop pairs");
  app.add_option("--queue", opt.queue, "single-thread mode queue")
      ->check(CLI::IsMember({"ours", "boost"}))
      ->needs(ops);
  app.add_option("--payload", opt.payload, "single-thread mode payload bytes")
      ->check(CLI::IsMember({8, 64}))
      ->needs(ops);
  app.add_option("--batch", opt.batch, "single-thread mode: pushes before each run of pops")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{fsae::bench::kSmallRing}))
      ->needs(ops);
  CLI11_PARSE(app, argc, argv);

  fsae::bench::Workload workload{};
  fsae::config::Loader loader;
  loader.bind(fsae::bench::workload_section(), workload);
  // --quick sets a short workload first; the file, --set and the shortcuts then override it.
  if (opt.quick) {
    config_options.overrides.insert(
        config_options.overrides.begin(),
        {"bench_ring.rounds=3", "bench_ring.items=2000000", "bench_ring.trips=100000"});
  }
  const auto shortcut = [&](const char* key, const std::string& value) {
    if (!value.empty()) config_options.overrides.push_back(std::string(key) + "=" + value);
  };
  shortcut("bench_ring.rounds", rounds);
  shortcut("bench_ring.items", items);
  shortcut("bench_ring.trips", trips);
  try {
    if (fsae::config::apply_config_options(config_options, loader, std::cout)) return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-bench-ring: %s\n", e.what());
    return 2;
  }
  opt.rounds = workload.rounds;
  opt.items = static_cast<std::uint64_t>(workload.items);
  opt.trips = static_cast<std::uint64_t>(workload.trips);
  try {
    if (app.count("--ops") > 0) {
      return fsae::bench::run_ops(opt);
    }
    return fsae::bench::run_comparison(opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fsae-bench-ring: %s\n", e.what());
    return 2;
  }
}
