// No heap calls per message after construction (drivers/README.md), counted by the alloc guard.
#include <gtest/gtest.h>

#include "drivers/ibeo/ibeo_parser.hpp"
#include "ibeo_test_frames.hpp"
#include "rt/alloc_guard.hpp"

namespace fsae::drivers::ibeo {
namespace {

TEST(IbeoAlloc, NoHeapCallsPerMessageAfterConstruction) {
  using namespace test;
  TestScan big = small_scan(1);
  big.points.assign(2000, TestPoint{1, 0, 0, -100, 1500, 20, 0});
  Bytes stream = {0x01, 0xAF, 0xFE};  // garbage
  append(stream, frame(0x2202, scan_payload(big)));
  append(stream, frame(0x2221, object_list_payload({object_bytes(1, 0xFFFF, 1)})));
  append(stream, frame(0x2030, error_payload(1, 0, 0, 0)));
  append(stream, frame(0x2030, Bytes(3, 0)));  // malformed
  Bytes reply = {0x11, 0x00, 0x02, 0x11, 0x80, 0x0C, 0, 0};
  append(stream, frame(0x2020, reply));
  append(stream, frame(0x2805, Bytes(40, 0)));
  IbeoParser parser(1024 + 44 + 20000);
  append(stream, frame(0x2805, Bytes(30000, 0x33)));  // oversized for this parser

  std::uint64_t messages = 0;
  auto sink = [&](const auto&) { ++messages; };
  parser.feed(stream, sink);  // warm-up
  ASSERT_TRUE(rt::alloc_counting_active());
  const rt::HeapCalls before = rt::thread_heap_calls();
  for (int i = 0; i < 50; ++i) {
    parser.feed(stream, sink);
    for (std::size_t off = 0; off < stream.size(); off += 1000) {  // and split feeding
      parser.feed(std::span(stream).subspan(off, std::min<std::size_t>(1000, stream.size() - off)),
                  sink);
    }
  }
  const rt::HeapCalls after = rt::thread_heap_calls();
  EXPECT_EQ((after - before).total(), 0U);
  EXPECT_EQ(messages, 101U * 6U);  // scan, objects, errors, error, reply, oversized error
  EXPECT_EQ(parser.counters().oversized, 101U);
}

}  // namespace
}  // namespace fsae::drivers::ibeo
