// The contract every wire-protocol parser keeps (issue 16; drivers/README.md conventions), one
// typed suite with each parser an instance (parser_adapters.hpp and its adapters):
// garbage never crashes and decodes nothing; a stream split at any point decodes as one feed;
// one damaged byte costs at most the message it hit (and, for line protocols, the next);
// the counters account for every byte; no heap call per message.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "rt/alloc_guard.hpp"
#include "tests/properties/binary_adapters.hpp"
#include "tests/properties/text_adapters.hpp"

namespace fsae::props {
namespace {

template <class A>
struct Decoded {
  std::vector<Fingerprint> items;
  Tally tally;
  std::string counters;
  testing::AssertionResult accounting = testing::AssertionSuccess();
};

// Feeds `bytes` cut at the given positions (ascending), then finishes the stream.
template <class A>
Decoded<A> decode(std::span<const std::uint8_t> bytes,
                  std::initializer_list<std::size_t> cuts = {}) {
  Decoded<A> d;
  d.tally.record = &d.items;
  auto parser = A::make();
  std::size_t at = 0;
  for (const std::size_t cut : cuts) {
    A::feed(*parser, bytes.subspan(at, cut - at), d.tally);
    at = cut;
  }
  A::feed(*parser, bytes.subspan(at), d.tally);
  d.accounting = A::accounting(*parser, bytes, d.tally);
  A::finish(*parser, d.tally);
  d.counters = drivers::to_string(parser->counters());
  return d;
}

std::vector<Fingerprint> messages_of(const std::vector<Fingerprint>& items) {
  std::vector<Fingerprint> out;
  for (const auto& f : items) {
    if (!f.error) out.push_back(f);
  }
  return out;
}

Bytes random_bytes(std::uint32_t seed, std::size_t n) {
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255);
  Bytes b(n);
  for (auto& x : b) x = static_cast<std::uint8_t>(byte(rng));
  return b;
}

// A valid stream with a damaged message (1) and a run of junk made of frame-start bytes of
// every protocol between messages 3 and 4: the split test then crosses error paths too.
template <class A>
Bytes mixed_stream() {
  const ValidStream v = A::valid_stream(6);
  Bytes b = v.bytes;
  b[(v.starts[1] + v.end_of(1)) / 2] ^= 0xFF;
  // ... '$', an Xbus header announcing 175 bytes, an IBEO header declaring 4 GiB, CR, LF.
  const Bytes junk = {0x00, 0xFF, '$', 'G', 0xFA, 0xFF, 0x36, 0xAF, 0xFE, 0xC0, 0xC2,
                      0,    0,    0,   0,   0xFF, 0xFF, 0xFF, 0xFF, 0,    0,    0,
                      0,    0,    0,   0,   0,    0,    0,    0,    '\r', 'x',  '\n'};
  b.insert(b.begin() + static_cast<std::ptrdiff_t>(v.starts[4]), junk.begin(), junk.end());
  return b;
}

template <class A>
class ParserContract : public testing::Test {};

struct AdapterNames {
  template <class A>
  // NOLINTNEXTLINE(readability-identifier-naming): GoogleTest's NameGenerator API
  static std::string GetName(int) {
    return A::kName;
  }
};

using Parsers = testing::Types<NmeaAdapter, XsensAdapter, IbeoAdapter, LowLevelAdapter>;
TYPED_TEST_SUITE(ParserContract, Parsers, AdapterNames);

TYPED_TEST(ParserContract, AValidStreamDecodesEveryMessageAndCountsNoError) {
  using A = TypeParam;
  constexpr std::size_t kN = 30;
  const ValidStream v = A::valid_stream(kN);
  const auto d = decode<A>(v.bytes);
  EXPECT_TRUE(d.accounting);
  EXPECT_EQ(d.tally.messages, kN) << d.counters;
  EXPECT_EQ(d.tally.errors, 0U) << d.counters;
  EXPECT_EQ(d.tally.unknown, 0U) << d.counters;
  auto parser = A::make();
  Tally t;
  A::feed(*parser, v.bytes, t);
  const auto& c = parser->counters();
  EXPECT_EQ(c.frames, kN);
  EXPECT_EQ(c.discarded_bytes, 0U) << d.counters;
  EXPECT_EQ(c.resyncs, 0U) << d.counters;
  EXPECT_EQ(c.errors(), 0U) << d.counters;
  // Every message is a different one: the fingerprints tell them apart.
  for (std::size_t i = 1; i < d.items.size(); ++i) {
    EXPECT_NE(d.items[i], d.items[i - 1]) << "message " << i;
  }
}

TYPED_TEST(ParserContract, GarbageNeverCrashesAndDecodesNothing) {
  using A = TypeParam;
  // Seeded, so a failure replays. A whole valid frame in uniform random bytes needs a frame
  // start, a length that fits and a matching checksum (or, for the text protocols, a line of
  // printable text of one of the decoded forms): for these seeds and lengths it does not occur.
  for (const std::uint32_t seed : {1U, 2U, 3U, 4U}) {
    const Bytes junk = random_bytes(seed, 64 * 1024);
    std::mt19937 rng(seed + 100);
    std::uniform_int_distribution<std::size_t> chunk(1, 700);
    auto parser = A::make();
    Tally t;
    std::size_t chunks = 0;
    for (std::size_t at = 0; at < junk.size();) {
      const std::size_t n = std::min(chunk(rng), junk.size() - at);
      A::feed(*parser, std::span(junk).subspan(at, n), t);
      at += n;
      // Every 16th chunk and the last: the text accountings count over all that was fed.
      if (++chunks % 16 == 0 || at == junk.size()) {
        ASSERT_TRUE(A::accounting(*parser, std::span(junk).first(at), t)) << "seed " << seed;
      }
    }
    A::finish(*parser, t);
    EXPECT_EQ(t.messages, 0U) << "seed " << seed << ": " << drivers::to_string(parser->counters());
  }
  // Long runs of one byte, among them every protocol's frame-start and line-end bytes.
  for (const int b : {0x00, 0xFF, 0x24 /* $ */, 0xFA, 0xAF, 0x0A /* \n */, 0x41 /* A */}) {
    const Bytes run(16 * 1024, static_cast<std::uint8_t>(b));
    const auto d = decode<A>(run);
    EXPECT_TRUE(d.accounting) << "run of " << int(b);
    EXPECT_EQ(d.tally.messages, 0U) << "run of " << int(b) << ": " << d.counters;
  }
}

TYPED_TEST(ParserContract, AValidStreamAfterGarbageDecodes) {
  using A = TypeParam;
  constexpr std::size_t kN = 40;
  const ValidStream v = A::valid_stream(kN);
  const auto clean = messages_of(decode<A>(v.bytes).items);
  for (const std::uint32_t seed : {11U, 12U, 13U}) {
    Bytes b = random_bytes(seed, 4096);
    const std::size_t shift = b.size();
    b.insert(b.end(), v.bytes.begin(), v.bytes.end());
    const auto d = decode<A>(b);
    EXPECT_TRUE(d.accounting) << "seed " << seed;
    const auto got = messages_of(d.items);
    // The garbage may swallow at most what a damaged message does.
    const std::size_t keep = kN - A::kLostAfterCorruption;
    ASSERT_GE(got.size(), keep) << "seed " << seed << ": " << d.counters;
    for (std::size_t i = 0; i < keep; ++i) {
      Fingerprint want = clean[kN - keep + i];
      if (A::kMessagesCarryOffsets) want.offset += shift;
      EXPECT_EQ(got[got.size() - keep + i], want) << "seed " << seed << " message " << i;
    }
  }
}

TYPED_TEST(ParserContract, AStreamSplitAtEveryPositionDecodesAsOneFeed) {
  using A = TypeParam;
  const Bytes b = mixed_stream<A>();
  const auto whole = decode<A>(b);
  ASSERT_TRUE(whole.accounting);
  ASSERT_GE(whole.tally.errors, 1U) << "the mixed stream should cross an error path";
  for (std::size_t cut = 0; cut <= b.size(); ++cut) {
    const auto split = decode<A>(b, {cut});
    ASSERT_EQ(split.items, whole.items) << "split at " << cut << " of " << b.size();
    ASSERT_EQ(split.counters, whole.counters) << "split at " << cut;
    ASSERT_TRUE(split.accounting) << "split at " << cut;
  }
  // And byte by byte, the hardest split of all.
  auto parser = A::make();
  Decoded<A> bytewise;
  bytewise.tally.record = &bytewise.items;
  for (std::size_t i = 0; i < b.size(); ++i)
    A::feed(*parser, std::span(b).subspan(i, 1), bytewise.tally);
  A::finish(*parser, bytewise.tally);
  EXPECT_EQ(bytewise.items, whole.items);
  EXPECT_EQ(drivers::to_string(parser->counters()), whole.counters);
}

TYPED_TEST(ParserContract, OneDamagedByteCostsOnlyItsMessage) {
  using A = TypeParam;
  constexpr std::size_t kN = 24;  // the IBEO stream then outlasts a damaged size field's wait
  const ValidStream v = A::valid_stream(kN);
  const auto clean = messages_of(decode<A>(v.bytes).items);
  ASSERT_EQ(clean.size(), kN);
  for (std::size_t k = 1; k <= 3; ++k) {  // every kind of message in each stream
    for (std::size_t at = v.starts[k]; at < v.end_of(k); ++at) {
      for (const int mask : {0xFF, 0x01, 0x80}) {
        Bytes b = v.bytes;
        b[at] = static_cast<std::uint8_t>(b[at] ^ mask);
        const auto d = decode<A>(b);
        ASSERT_TRUE(d.accounting) << "message " << k << " byte " << at << " ^ " << int(mask);
        const auto got = messages_of(d.items);
        const std::size_t lost_to = k + A::kLostAfterCorruption;  // last message that may go
        const std::size_t tail = kN - 1 - lost_to;
        ASSERT_GE(got.size(), k + tail)
            << "message " << k << " byte " << at << " ^ " << int(mask) << ": " << d.counters;
        for (std::size_t i = 0; i < k; ++i) {
          ASSERT_EQ(got[i], clean[i]) << "before: message " << i << ", damage at " << at;
        }
        for (std::size_t i = 0; i < tail; ++i) {
          ASSERT_EQ(got[got.size() - tail + i], clean[lost_to + 1 + i])
              << "after: message " << lost_to + 1 + i << ", damage at byte " << at << " ^ "
              << int(mask) << " (" << d.counters << ")";
        }
      }
    }
  }
}

TYPED_TEST(ParserContract, NoHeapCallPerMessage) {
  using A = TypeParam;
  const ValidStream v = A::valid_stream(24);
  const Bytes mixed = mixed_stream<A>();
  const Bytes junk = random_bytes(7, 8192);
  auto parser = A::make();
  Tally t;                       // counts only: record stays null
  A::feed(*parser, v.bytes, t);  // warm-up
  ASSERT_TRUE(rt::alloc_counting_active());
  const rt::HeapCalls before = rt::thread_heap_calls();
  for (int i = 0; i < 20; ++i) {
    A::feed(*parser, v.bytes, t);
    A::feed(*parser, mixed, t);
    A::feed(*parser, junk, t);
    for (std::size_t at = 0; at < v.bytes.size(); at += 7) {
      A::feed(*parser,
              std::span(v.bytes).subspan(at, std::min<std::size_t>(7, v.bytes.size() - at)), t);
    }
  }
  const rt::HeapCalls used = rt::thread_heap_calls() - before;
  EXPECT_EQ(used.total(), 0U) << used.allocations << " allocations, " << used.frees << " frees";
  EXPECT_GE(t.messages, 20U * 2U * 24U);
}

}  // namespace
}  // namespace fsae::props
