#pragma once
// Device-side Xbus encoding: frames of any length (extended length above 254 bytes) and
// big-endian reals at each precision (protocols.md §2.1, §2.4). The drivers hold only the
// host-side builders, whose payloads are short commands.

#include <cstdint>
#include <string>

#include "drivers/xsens/xsens_messages.hpp"

namespace fsae::sim::xbus {

// Appends one value to a payload.
void put_u8(std::string& p, std::uint8_t v);
void put_u16(std::string& p, std::uint16_t v);
void put_u32(std::string& p, std::uint32_t v);
void put_real(std::string& p, double v, drivers::xsens::Precision precision);

// Appends PRE BID MID LEN [ext] DATA CS to out.
void append_frame(std::string& out, std::uint8_t mid, const std::string& payload);

}  // namespace fsae::sim::xbus
