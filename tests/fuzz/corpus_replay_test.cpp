// Replays a fuzz target's seed corpus in ordinary builds: every seed whole, every prefix, and
// every seed with each byte flipped in turn. A parser that crashes, hangs or trips a sanitizer
// on any of them fails here, long before a fuzzer would be run.
#include <gtest/gtest.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

std::vector<std::vector<std::uint8_t>> load_corpus() {
  std::vector<std::vector<std::uint8_t>> seeds;
  for (const auto& entry : std::filesystem::directory_iterator(FSAE_FUZZ_CORPUS)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream in(entry.path(), std::ios::binary);
    seeds.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  return seeds;
}

TEST(FuzzCorpusReplay, SeedsPrefixesAndByteFlipsAreSurvived) {
  const auto seeds = load_corpus();
  ASSERT_FALSE(seeds.empty()) << "no seeds in " << FSAE_FUZZ_CORPUS;
  for (const auto& seed : seeds) {
    LLVMFuzzerTestOneInput(seed.data(), seed.size());
    for (std::size_t n = 0; n < seed.size(); ++n) LLVMFuzzerTestOneInput(seed.data(), n);
    auto flipped = seed;
    for (std::size_t i = 0; i < flipped.size(); ++i) {
      flipped[i] = static_cast<std::uint8_t>(flipped[i] ^ 0xFF);
      LLVMFuzzerTestOneInput(flipped.data(), flipped.size());
      flipped[i] = seed[i];
    }
  }
}

}  // namespace
