// Framing: split-anywhere feeding, garbage, interleaving, oversized sentences, checksum rules,
// counters and the no-heap-per-message guarantee.
#include <gtest/gtest.h>

#include <random>

#include "rt/alloc_guard.hpp"
#include "tests/drivers/nmea/nmea_test_util.hpp"

namespace fsae::drivers::nmea::test {
namespace {

const std::string kGga =
    sentence("GPGGA,145243.000,3401.9764,N,11744.8274,W,2,10,0.87,234.7,M,-33.2,M,0000,0000");
const std::string kRmc =
    sentence("GPRMC,145243.000,A,3401.9764,N,11744.8274,W,0.00,119.27,030610,,,D");
const std::string kVtg = sentence("GPVTG,119.27,T,,M,0.00,N,0.00,K,D");
const std::string kGsv = sentence("GPGSV,3,3,11,31,19,169,29,21,16,136,28,09,11,039,34");

NmeaParams params(bool lenient, int max_chars) {
  NmeaParams p = nmea_section().defaults();
  p.lenient_checksum = lenient;
  p.max_sentence_chars = max_chars;
  return p;
}

// Message kinds and error reasons in order, as a compact string for comparisons.
std::string kinds(const std::vector<Item>& items) {
  std::string out;
  for (const auto& it : items) {
    static constexpr const char* kNames[] = {"E", "GGA", "RMC", "VTG", "GSA", "GSV", "GST", "ACK"};
    out += kNames[it.index()];
    if (const auto* e = std::get_if<ParseError>(&it))
      out += std::string("(") + to_string(e->reason) + ")";
    out += ' ';
  }
  return out;
}

TEST(NmeaStream, ByteByByteAndRandomChunksGiveTheSameMessages) {
  const std::string stream = kGga + "junk" + kRmc + kVtg + "$GPGGA,1*00\r\n" + kGsv;
  Parser whole;
  const auto expected = parse_all(whole, stream);
  ASSERT_EQ(kinds(expected), "GGA RMC VTG E(bad checksum) GSV ");

  Parser bytewise;
  std::vector<Item> got;
  for (const char c : stream) {
    const auto b = static_cast<std::uint8_t>(c);
    bytewise.feed(std::span(&b, 1), [&](const auto& m) { got.emplace_back(m); });
  }
  ASSERT_EQ(kinds(got), kinds(expected));
  EXPECT_EQ(std::get<Rmc>(got[1]).track_deg, std::get<Rmc>(expected[1]).track_deg);

  std::mt19937 rng(42);
  for (int trial = 0; trial < 200; ++trial) {
    Parser chunked;
    std::vector<Item> out;
    std::size_t pos = 0;
    while (pos < stream.size()) {
      const std::size_t n = std::min<std::size_t>(rng() % 17, stream.size() - pos);
      chunked.feed(bytes_of(std::string_view(stream).substr(pos, n)),
                   [&](const auto& m) { out.emplace_back(m); });
      pos += n;
    }
    ASSERT_EQ(kinds(out), kinds(expected)) << "trial " << trial;
    EXPECT_EQ(std::get<ParseError>(out[3]).offset, std::get<ParseError>(expected[3]).offset);
    EXPECT_EQ(chunked.counters().bytes, stream.size());
    EXPECT_EQ(chunked.counters().frames, 4U);
  }
}

TEST(NmeaStream, ChecksumRules) {
  // Lower-case hex is accepted on input (§3.1); 0x5F written as "5f".
  std::string lower = kGga;
  lower[lower.size() - 3] = 'f';
  EXPECT_EQ(kinds(parse_all(lower)), "GGA ");
  std::string wrong = kGga;
  wrong[wrong.size() - 3] = 'E';
  EXPECT_EQ(error_of(wrong), ErrorReason::bad_checksum);
  EXPECT_EQ(error_of("$GPVTG,119.27,T,,M,0.00,N,0.00,K,D*G1\r\n"), ErrorReason::bad_checksum);
  EXPECT_EQ(error_of("$GPVTG,119.27,T,,M,0.00,N,0.00,K,D*\r\n"), ErrorReason::bad_checksum);

  const std::string bare = "$GPVTG,119.27,T,,M,0.00,N,0.00,K,D\r\n";
  EXPECT_EQ(error_of(bare), ErrorReason::missing_checksum);
  Parser lenient(params(true, 96));
  EXPECT_EQ(kinds(parse_all(lenient, bare)), "VTG ");
  EXPECT_EQ(kinds(parse_all(lenient, wrong)), "E(bad checksum) ");  // a wrong one still fails
  EXPECT_EQ(lenient.counters().checksum_errors, 1U);
  EXPECT_FALSE(nmea_section().defaults().lenient_checksum);
}

TEST(NmeaStream, LengthLimitIsCountedFromDollarToLineFeed) {
  // Bodies padded with a trailing field so the whole sentence is exactly N characters:
  // '$' + body + "*HH" + CR LF = body + 6.
  const auto of_length = [](std::size_t n) {
    std::string body = "GPXXX,";
    body.append(n - 6 - body.size(), '1');
    return sentence(body);
  };
  ASSERT_EQ(of_length(82).size(), 82U);
  Parser strict(params(false, 82));
  EXPECT_TRUE(parse_all(strict, of_length(82)).empty());  // accepted (unknown type)
  EXPECT_EQ(strict.counters().unknown, 1U);
  EXPECT_EQ(kinds(parse_all(strict, of_length(83) + kVtg)), "E(oversized) VTG ");
  EXPECT_EQ(strict.counters().oversized, 1U);
  // The default leaves room for the QStarz's 83-character GGA, up to 96.
  ASSERT_EQ(kGga.size(), 83U);
  EXPECT_EQ(kinds(parse_all(kGga)), "GGA ");
  EXPECT_EQ(kinds(parse_all(of_length(96))), "");
  EXPECT_EQ(kinds(parse_all(of_length(97))), "E(oversized) ");
}

TEST(NmeaStream, EndlessSentenceIsOversizedOnceAndMemoryStaysBounded) {
  Parser parser(params(false, 82));
  std::string flood = "$GPGGA,";
  flood.append(100000, '7');
  const auto items = parse_all(parser, flood + "\r\n" + kRmc);
  EXPECT_EQ(kinds(items), "E(oversized) RMC ");
  EXPECT_EQ(parser.counters().oversized, 1U);
  EXPECT_GT(parser.counters().discarded_bytes, 99000U);
}

TEST(NmeaStream, GarbageAndInterleavingResyncAndAreCounted) {
  Parser parser;
  // Binary noise, a sentence cut by a new '$', a NUL inside a sentence, a comment line.
  std::string stream = std::string("\x00\xff\x13garbage", 10) + kGga + "$GPRMC,145243.000,A,340" +
                       kRmc + "$GPVTG,1" + std::string(1, '\0') + "19.27\r\n# comment\r\n" + kVtg;
  const auto items = parse_all(parser, stream);
  EXPECT_EQ(kinds(items), "GGA E(truncated) RMC E(truncated) VTG ");
  const auto& c = parser.counters();
  EXPECT_EQ(c.frames, 3U);
  EXPECT_EQ(c.malformed, 2U);
  EXPECT_EQ(c.resyncs, 2U);  // leading garbage; the NUL through the comment line
  EXPECT_EQ(c.discarded_bytes, 10U + 1U + 5U + 9U);  // noise; NUL, "19.27", "# comment"
  EXPECT_EQ(c.bytes, stream.size());
  EXPECT_EQ(std::get<ParseError>(items[1]).offset, 10U + kGga.size());
}

TEST(NmeaStream, SentenceWithoutLineEndIsEmittedAtItsChecksum) {
  std::string gga = kGga.substr(0, kGga.size() - 2);  // no CR LF
  const auto items = parse_all(gga + gga);
  EXPECT_EQ(kinds(items), "GGA GGA ");
}

TEST(NmeaStream, NoHeapCallsPerMessageAfterTheFirst) {
  ASSERT_TRUE(fsae::rt::alloc_counting_active()) << "link $<TARGET_OBJECTS:fsae_alloc_guard>";
  std::string stream;
  for (int i = 0; i < 50; ++i) stream += kGga + kRmc + kVtg + kGsv + "noise" + "$GPGGA,1*00\r\n";
  Parser parser;
  std::size_t count = 0;
  auto sink = [&](const auto&) { ++count; };
  parser.feed(bytes_of(kGga), sink);
  const auto before = fsae::rt::thread_heap_calls();
  parser.feed(bytes_of(stream), sink);
  const auto calls = fsae::rt::thread_heap_calls() - before;
  EXPECT_EQ(calls.total(), 0U);
  EXPECT_EQ(count, 1U + 50U * 5U);
}

}  // namespace
}  // namespace fsae::drivers::nmea::test
