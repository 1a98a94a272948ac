#pragma once
// make_xsens_decoder() with a parser configuration (e.g. a capture of a device whose legacy
// output mode differs from the original car's). The no-argument form in stream_decoder.hpp
// assumes the original car's layout.

#include <memory>

#include "drivers/stream_decoder.hpp"
#include "drivers/xsens/xsens_parser.hpp"

namespace fsae::drivers::xsens {

[[nodiscard]] std::unique_ptr<StreamDecoder> make_xsens_decoder(const XsensParserConfig& config);

// The JSON objects the decoder emits, also useful to logging tools.
[[nodiscard]] nlohmann::ordered_json to_json(const XsensData& data);
[[nodiscard]] nlohmann::ordered_json to_json(const XsensReply& reply);

}  // namespace fsae::drivers::xsens
