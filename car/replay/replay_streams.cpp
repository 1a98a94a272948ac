#include "car/replay/replay_streams.hpp"

#include <stdexcept>
#include <string>

#include "car/run/run_writer.hpp"
#include "config/params.hpp"
#include "drivers/ibeo/ibeo_params.hpp"
#include "drivers/lowlevel/lowlevel_params.hpp"
#include "drivers/nmea/nmea_params.hpp"
#include "drivers/xsens/xsens_params.hpp"

namespace fsae::car {
namespace {

namespace fs = std::filesystem;

// The capture of `device`, its header checked, and the set-up it records loaded into params.
template <class Params>
fs::path capture_with_setup(const fs::path& run_dir, msg::Device device,
                            const config::Section<Params>& section, Params& params) {
  const char* name = kDeviceFileNames[static_cast<std::size_t>(device)];
  const fs::path file = run_dir / "captures" / (std::string(name) + ".cap");
  if (!fs::exists(file)) throw std::runtime_error(file.string() + ": missing (truncated run?)");
  const drivers::CaptureSummary h = drivers::read_capture_header(file);
  if (h.device_name != name) {
    throw std::runtime_error(file.string() + ": a capture of '" + h.device_name + "', expected '" +
                             name + "'");
  }
  config::Loader loader;
  loader.bind(section, params);
  try {
    loader.load_string(h.setup_toml, file.string() + " (set-up)");
  } catch (const std::exception& e) {
    throw std::runtime_error(file.string() + ": its recorded set-up does not load: " + e.what());
  }
  return file;
}

}  // namespace

std::unique_ptr<ReplayStreams> open_replay_streams(const fs::path& run_dir) {
  auto s = std::make_unique<ReplayStreams>();
  drivers::nmea::NmeaParams nmea{};
  drivers::xsens::XsensParams xsens{};
  drivers::ibeo::IbeoParams ibeo{};
  drivers::lowlevel::LowLevelParams lowlevel{};
  const fs::path gps =
      capture_with_setup(run_dir, msg::Device::gps, drivers::nmea::nmea_section(), nmea);
  const fs::path imu =
      capture_with_setup(run_dir, msg::Device::imu, drivers::xsens::xsens_params(), xsens);
  const fs::path lidar =
      capture_with_setup(run_dir, msg::Device::lidar, drivers::ibeo::ibeo_section(), ibeo);
  const fs::path ll = capture_with_setup(run_dir, msg::Device::lowlevel,
                                         drivers::lowlevel::lowlevel_section(), lowlevel);
  s->gps = std::make_unique<ReplaySource<drivers::nmea::Parser, GpsRouter<ReplayTargets>>>(
      gps, std::make_unique<drivers::nmea::Parser>(nmea),
      GpsRouter<ReplayTargets>{&s->to, &s->epochs}, &s->epochs);
  s->imu = std::make_unique<ReplaySource<drivers::xsens::XsensParser, ImuRouter<ReplayTargets>>>(
      imu, std::make_unique<drivers::xsens::XsensParser>(drivers::xsens::make_parser_config(xsens)),
      ImuRouter<ReplayTargets>{&s->to});
  s->lidar = std::make_unique<ReplaySource<drivers::ibeo::IbeoParser, LidarRouter<ReplayTargets>>>(
      lidar,
      std::make_unique<drivers::ibeo::IbeoParser>(static_cast<std::size_t>(ibeo.max_payload_bytes)),
      LidarRouter<ReplayTargets>{&s->to});
  s->lowlevel =
      std::make_unique<ReplaySource<drivers::lowlevel::Parser, LowLevelRouter<ReplayTargets>>>(
          ll, std::make_unique<drivers::lowlevel::Parser>(), LowLevelRouter<ReplayTargets>{&s->to});
  return s;
}

}  // namespace fsae::car
