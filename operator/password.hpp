#pragma once
// The console's password: a libsodium crypto_pwhash_str hash (Argon2id, interactive limits) in
// operator.password_file, written by `fsae-operator passwd FILE`. Blocking: hashing costs
// ~0.1 s and 64 MiB by design; never called from anything timed.

#include <string>

namespace fsae::op {

// Throws std::runtime_error when libsodium cannot start or hash (out of memory).
[[nodiscard]] std::string hash_password_blocking(const std::string& password);
[[nodiscard]] bool verify_password_blocking(const std::string& hash, const std::string& password);

// Writes the hash with mode 0600 so that `path` holds the old hash or the new one, never a
// part: a temporary file created 0600 beside it, fsync'd, renamed over it. Throws naming path.
void write_password_file_blocking(const std::string& path, const std::string& hash);
// The hash in `path`; throws naming the file when it is missing, empty or not a hash.
[[nodiscard]] std::string read_password_file_blocking(const std::string& path);

// `fsae-operator passwd FILE`: one line from `in` (at least 8 characters) -> FILE. Exit code.
int run_passwd_blocking(const std::string& path, std::istream& in, std::ostream& err);

}  // namespace fsae::op
