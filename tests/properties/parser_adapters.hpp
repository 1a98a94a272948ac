#pragma once
// One adapter per wire-protocol parser, so parser_contract_test.cpp states each contract once
// for all of them (issue 16). An adapter makes a valid stream of N messages (each decodes to
// exactly one message), feeds bytes into its parser and reduces what comes out to comparable
// fingerprints, and states the byte accounting its parser's counters promise (read from the
// parser's header, written again here). The message bytes are built here, independently of the
// parsers' own encoders where the project has any.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "drivers/parser_counters.hpp"

namespace fsae::props {

using Bytes = std::vector<std::uint8_t>;

// What one decoded item is, reduced to what tells items apart in these streams: each adapter
// puts the message's index (or a value derived from it) in `tag`, and a stream offset where
// the parser reports one.
struct Fingerprint {
  bool error = false;
  int kind = 0;
  std::int64_t tag = 0;
  std::uint64_t offset = 0;
  bool operator==(const Fingerprint&) const = default;
};

inline std::ostream& operator<<(std::ostream& os, const Fingerprint& f) {
  return os << (f.error ? "error" : "message") << "{kind=" << f.kind << " tag=" << f.tag
            << " offset=" << f.offset << "}";
}

// What a sink saw. `record` is null where the test counts only (no allocation per message).
struct Tally {
  std::uint64_t messages = 0;     // decoded messages, errors and unknown-type items not included
  std::uint64_t errors = 0;       // ParseError items
  std::uint64_t unknown = 0;      // items the parser emits for frames it does not decode
  std::uint64_t frame_bytes = 0;  // bytes of the messages' frames, where the parser tells
  std::vector<Fingerprint>* record = nullptr;

  void message(int kind, std::int64_t tag, std::uint64_t offset = 0) {
    ++messages;
    if (record != nullptr) record->push_back({false, kind, tag, offset});
  }
  void error(int kind, std::uint64_t offset) {
    ++errors;
    if (record != nullptr) record->push_back({true, kind, 0, offset});
  }
};

// A stream of messages, each of which decodes to exactly one message; starts[i] is where
// message i begins.
struct ValidStream {
  Bytes bytes;
  std::vector<std::size_t> starts;
  void add(std::span<const std::uint8_t> message) {
    starts.push_back(bytes.size());
    bytes.insert(bytes.end(), message.begin(), message.end());
  }
  void add(std::string_view text) {
    add(std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  }
  [[nodiscard]] std::size_t end_of(std::size_t i) const {
    return i + 1 < starts.size() ? starts[i + 1] : bytes.size();
  }
};

inline std::uint64_t count_of(std::span<const std::uint8_t> bytes, std::uint8_t value) {
  return static_cast<std::uint64_t>(std::count(bytes.begin(), bytes.end(), value));
}

// The promises every parser's counters make, whatever the protocol (drivers/parser_counters.hpp):
// every byte fed is counted; a resync discards at least one byte; every error and message the
// sink saw is counted once.
inline testing::AssertionResult common_accounting(const drivers::ParserCounters& c,
                                                  std::uint64_t fed, const Tally& t,
                                                  bool emits_unknown) {
  const std::string seen = drivers::to_string(c);
  if (c.bytes != fed) {
    return testing::AssertionFailure()
           << "bytes counted " << c.bytes << " != fed " << fed << " (" << seen << ")";
  }
  if (c.resyncs > c.discarded_bytes || c.discarded_bytes > c.bytes) {
    return testing::AssertionFailure() << "want resyncs <= discarded_bytes <= bytes: " << seen;
  }
  if (t.messages != c.frames) {
    return testing::AssertionFailure() << "the sink saw " << t.messages
                                       << " messages, frames = " << c.frames << " (" << seen << ")";
  }
  if (t.errors != c.errors()) {
    return testing::AssertionFailure() << "the sink saw " << t.errors << " errors, counters say "
                                       << c.errors() << " (" << seen << ")";
  }
  if (emits_unknown && t.unknown != c.unknown) {
    return testing::AssertionFailure()
           << "the sink saw " << t.unknown << " unknown items, counters say " << c.unknown << " ("
           << seen << ")";
  }
  return testing::AssertionSuccess();
}

}  // namespace fsae::props
