#pragma once
// Latency histograms on disk in cyclictest's --histfile layout ("BUCKET COUNT" lines of 1 µs
// buckets, '#' comment lines with "Min Latencies:", "Max Latencies:" and "Histogram Overflows:"),
// so that our loop's runs and cyclictest's runs are read back and summarised by the same code.

#include <filesystem>
#include <string>

#include "rt/latency_histogram.hpp"

namespace fsae::rt {

// The file's text: the non-empty buckets and the summary comments.
[[nodiscard]] std::string format_histogram_file(const LatencyHistogram& histogram);

// Adds the file's samples into `into` (whose bound sets the overflow bucket). Accepts a file
// with one histogram column (cyclictest -t1, or ours). Throws std::runtime_error naming the
// file and line of anything it cannot read.
void read_histogram_file(const std::filesystem::path& path, LatencyHistogram& into);

}  // namespace fsae::rt
