#pragma once
// A sink for IbeoParser::feed that records what it saw, for the tests.

#include <memory>
#include <string>
#include <vector>

#include "drivers/ibeo/ibeo_parser.hpp"

namespace fsae::drivers::ibeo::test {

struct Collector {
  std::vector<std::string> events;  // "scan 42", "objects 2", "errors", "reply 17", "error @30"
  std::vector<std::string> reasons;
  std::unique_ptr<IbeoScan> last_scan = std::make_unique<IbeoScan>();
  std::unique_ptr<IbeoObjectList> last_objects = std::make_unique<IbeoObjectList>();
  IbeoErrorWarning last_errors;
  IbeoCommandReply last_reply;

  void operator()(const IbeoScan& s) {
    *last_scan = s;
    events.push_back("scan " + std::to_string(s.scan_number));
  }
  void operator()(const IbeoObjectList& l) {
    *last_objects = l;
    events.push_back("objects " + std::to_string(l.object_count));
  }
  void operator()(const IbeoErrorWarning& e) {
    last_errors = e;
    events.push_back("errors");
  }
  void operator()(const IbeoCommandReply& r) {
    last_reply = r;
    events.push_back("reply " + std::to_string(r.command_id));
  }
  void operator()(const ParseError& e) {
    events.push_back("error @" + std::to_string(e.offset));
    reasons.emplace_back(e.reason);
  }
};

}  // namespace fsae::drivers::ibeo::test
