#include "control/map/map_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "control/map/geojson.hpp"

namespace fsae::control::map {

namespace {

bool is_geojson(const std::filesystem::path& path) {
  const auto ext = path.extension();
  return ext == ".geojson" || ext == ".json";
}

Status sys_fail(const std::filesystem::path& path, const char* what, int err) {
  return Status::failure(path.string() + ": " + what + ": " + std::strerror(err));
}

// Closes on scope exit; close() errors matter only where it is called explicitly.
struct Fd {
  int fd = -1;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

Status write_all(int fd, std::string_view text, const std::filesystem::path& tmp) {
  while (!text.empty()) {
    const ssize_t n = ::write(fd, text.data(), text.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      return sys_fail(tmp, "cannot write temporary file", errno);
    }
    text.remove_prefix(static_cast<std::size_t>(n));
  }
  return Status::success();
}

}  // namespace

Status load_map_file_blocking(const std::filesystem::path& path, Map& out) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return Status::failure(path.string() + ": cannot open: " + ec.message());
  if (size > kMaxMapFileBytes) {
    return Status::failure(path.string() + ": file is " + std::to_string(size) +
                           " bytes (at most " + std::to_string(kMaxMapFileBytes) + ")");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::failure(path.string() + ": cannot open: " + std::strerror(errno));
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) return Status::failure(path.string() + ": read error");
  const std::string text = buf.str();
  return is_geojson(path) ? parse_geojson(text, path.string(), out)
                          : parse_wyp(text, path.string(), out);
}

Status write_file_atomic_blocking(const std::filesystem::path& path, std::string_view text) {
  const std::filesystem::path dir =
      path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  // Same directory as the target: rename() is atomic only within one file system.
  // Built by appends: g++ 12 -O3 flags `"." + name + ...` with a false -Wrestrict.
  std::string tmp_leaf(1, '.');
  tmp_leaf.append(path.filename().string()).append(".tmp.XXXXXX");
  std::string tmp_name = (dir / tmp_leaf).string();
  Fd tmp{::mkstemp(tmp_name.data())};
  if (tmp.fd < 0) return sys_fail(tmp_name, "cannot create temporary file", errno);
  const std::filesystem::path tmp_path(tmp_name);
  auto abandon = [&](Status s) {
    ::unlink(tmp_name.c_str());
    return s;
  };
  if (Status s = write_all(tmp.fd, text, tmp_path); !s.ok()) return abandon(s);
  if (::fsync(tmp.fd) != 0) return abandon(sys_fail(tmp_path, "fsync", errno));
  // mkstemp makes 0600; a map is an ordinary shared document.
  if (::fchmod(tmp.fd, 0644) != 0) return abandon(sys_fail(tmp_path, "fchmod", errno));
  const int fd = tmp.fd;
  tmp.fd = -1;
  if (::close(fd) != 0) return abandon(sys_fail(tmp_path, "close", errno));
  if (::rename(tmp_name.c_str(), path.c_str()) != 0) {
    return abandon(sys_fail(path, "cannot replace", errno));
  }
  Fd d{::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC)};
  if (d.fd < 0 || ::fsync(d.fd) != 0) {
    // The new file is in place; only its durability across a power cut is in doubt.
    return sys_fail(dir, "fsync of the directory after the rename", errno);
  }
  return Status::success();
}

Status save_map_file_blocking(const std::filesystem::path& path, const Map& m, WypVersion version) {
  std::string text;
  Status s = is_geojson(path) ? format_geojson(m, text) : format_wyp(m, version, text);
  if (!s.ok()) return Status::failure(path.string() + ": " + s.error);
  return write_file_atomic_blocking(path, text);
}

}  // namespace fsae::control::map
