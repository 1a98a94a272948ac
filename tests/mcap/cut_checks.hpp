#pragma once
// What a writer killed mid-run leaves, checked one way for made messages and for a real run:
// the temp file as it stood after a chunk's flush, and the finished file cut inside the next
// chunk, must both read as exactly the chunks before (no error, not complete).
#include <gtest/gtest.h>

#include <filesystem>
#include <initializer_list>
#include <vector>

#include "car/mcap/mcap_reader.hpp"
#include "car/mcap/mcap_writer.hpp"

namespace fsae::mcap::test {

inline std::uint64_t messages_in_first(const std::vector<ChunkInfo>& chunks, std::size_t n) {
  std::uint64_t m = 0;
  for (std::size_t k = 0; k < n && k < chunks.size(); ++k) m += chunks[k].messages;
  return m;
}

// snapshot: the temp file copied right after chunk k's flush; whole: the finished file, cut
// (into `scratch`) `into` bytes inside chunk k + 1 for each value given.
inline void expect_reads_as_first_chunks(const std::filesystem::path& snapshot,
                                         const std::filesystem::path& whole,
                                         const std::filesystem::path& scratch,
                                         const std::vector<ChunkInfo>& chunks, std::size_t k,
                                         std::initializer_list<std::uint64_t> into) {
  namespace fs = std::filesystem;
  const std::uint64_t want = messages_in_first(chunks, k + 1);
  const ReadResult r = read_mcap(snapshot);
  EXPECT_FALSE(r.complete);
  EXPECT_EQ(r.chunks, k + 1);
  EXPECT_EQ(r.messages, want) << "after chunk " << k;
  if (k + 1 >= chunks.size()) return;
  for (const std::uint64_t n : into) {
    fs::copy_file(whole, scratch, fs::copy_options::overwrite_existing);
    fs::resize_file(scratch, chunks[k + 1].start_offset + n);
    const ReadResult c = read_mcap(scratch);
    EXPECT_FALSE(c.complete);
    EXPECT_EQ(c.messages, want) << "cut " << n << " bytes into chunk " << k + 1;
    EXPECT_NE(c.cut_short.find("inside a Chunk"), std::string::npos) << c.cut_short;
  }
}

}  // namespace fsae::mcap::test
