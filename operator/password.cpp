#include "operator/password.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <istream>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace fsae::op {
namespace {

void start_sodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
}

}  // namespace

std::string hash_password_blocking(const std::string& password) {
  start_sodium();
  char out[crypto_pwhash_STRBYTES];
  if (crypto_pwhash_str(out, password.data(), password.size(), crypto_pwhash_OPSLIMIT_INTERACTIVE,
                        crypto_pwhash_MEMLIMIT_INTERACTIVE) != 0) {
    throw std::runtime_error("crypto_pwhash_str failed (out of memory?)");
  }
  return out;
}

bool verify_password_blocking(const std::string& hash, const std::string& password) {
  start_sodium();
  return crypto_pwhash_str_verify(hash.c_str(), password.data(), password.size()) == 0;
}

void write_password_file_blocking(const std::string& path, const std::string& hash) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error(tmp + ": cannot create: " + std::strerror(errno));
  const std::string text = hash + "\n";
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) &&
                  ::fsync(fd) == 0;
  ::close(fd);
  if (!ok || ::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw std::runtime_error(path + ": cannot write: " + why);
  }
}

std::string read_password_file_blocking(const std::string& path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(path +
                             ": cannot open the password file (set it with "
                             "`fsae-operator passwd " +
                             path + "`)");
  std::string hash;
  std::getline(in, hash);
  if (hash.rfind("$argon2", 0) != 0) {
    throw std::runtime_error(path + ": not a crypto_pwhash_str hash");
  }
  return hash;
}

int run_passwd_blocking(const std::string& path, std::istream& in, std::ostream& err) {
  std::string password;
  if (!std::getline(in, password)) {
    err << "fsae-operator passwd: no password on standard input\n";
    return 2;
  }
  // A short password falls to an offline guess at the hash in hours even at Argon2's cost.
  if (password.size() < 8) {
    err << "fsae-operator passwd: the password must have at least 8 characters, got "
        << password.size() << "\n";
    return 2;
  }
  try {
    write_password_file_blocking(path, hash_password_blocking(password));
  } catch (const std::exception& e) {
    err << "fsae-operator passwd: " << e.what() << "\n";
    return 2;
  }
  return 0;
}

}  // namespace fsae::op
