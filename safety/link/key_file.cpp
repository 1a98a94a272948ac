#include "safety/link/key_file.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

namespace fsae::safety {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw KeyFileError("key file '" + path + "': " + what);
}

std::string errno_text(int err) {
  return std::strerror(err);
}

struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

LinkKey load_key_file(const std::string& path) {
  Fd f{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW)};
  if (f.fd < 0) {
    const int err = errno;
    fail(path, (err == ENOENT ? "missing (" : "cannot open (") + errno_text(err) + ")");
  }
  struct stat st {};
  if (::fstat(f.fd, &st) != 0) fail(path, "cannot stat (" + errno_text(errno) + ")");
  if (!S_ISREG(st.st_mode)) fail(path, "not a regular file");
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    fail(path,
         std::string("mode ") + mode + " is readable or writable by group or others (chmod 600)");
  }
  if (st.st_size != static_cast<off_t>(kKeyBytes)) {
    fail(path, "is " + std::to_string(st.st_size) + " bytes, expected " +
                   std::to_string(kKeyBytes) + " raw bytes");
  }
  LinkKey key;
  std::size_t got = 0;
  while (got < kKeyBytes) {
    const ssize_t n = ::read(f.fd, key.bytes.data() + got, kKeyBytes - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) fail(path, "short read (" + (n < 0 ? errno_text(errno) : "end of file") + ")");
    got += static_cast<std::size_t>(n);
  }
  return key;
}

void generate_key_file(const std::string& path) {
  if (sodium_init() < 0) fail(path, "libsodium failed to initialise");
  LinkKey key;
  crypto_auth_keygen(key.bytes.data());
  Fd f{::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600)};
  if (f.fd < 0) fail(path, "cannot create (" + errno_text(errno) + ")");
  const ssize_t n = ::write(f.fd, key.bytes.data(), kKeyBytes);
  sodium_memzero(key.bytes.data(), kKeyBytes);
  if (n != static_cast<ssize_t>(kKeyBytes) || ::fsync(f.fd) != 0) {
    const int err = errno;
    ::unlink(path.c_str());  // no half-written key left behind
    fail(path, "write failed (" + errno_text(err) + ")");
  }
}

}  // namespace fsae::safety
