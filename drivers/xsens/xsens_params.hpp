#pragma once
// Declared parameters of the Xsens driver: TOML table [drivers.xsens] (config/README.md).

#include <cstdint>
#include <string>

#include "config/params.hpp"
#include "drivers/xsens/xsens_configurator.hpp"
#include "drivers/xsens/xsens_parser.hpp"

namespace fsae::drivers::xsens {

struct XsensParams {
  std::string mode;  // "legacy" (the original car's MTi) or "mtdata2" (mk4+)
  double reply_timeout_s;
  int attempts;
  int max_wakeups;
  int rate_hz;
  std::int64_t legacy_output_mode;
  std::int64_t legacy_output_settings;
  std::string mtdata2_orientation;
  std::string mtdata2_frame;
  std::string mtdata2_precision;
  bool mtdata2_free_accel;
  bool mtdata2_mag;
  int max_payload_bytes;
};

[[nodiscard]] const config::Section<XsensParams>& xsens_params();

// Throws std::invalid_argument naming the key when values are individually in range but do
// not combine (a legacy rate whose period is out of range, an MTData2 rate not dividing 400).
[[nodiscard]] XsensDeviceSetup make_device_setup(const XsensParams& params);
[[nodiscard]] ConfiguratorTiming make_timing(const XsensParams& params);
[[nodiscard]] XsensParserConfig make_parser_config(const XsensParams& params);

}  // namespace fsae::drivers::xsens
