#pragma once
// The pre-shared heartbeat key: exactly 32 raw bytes in a file that only its owner can read.
// Start-up only (file I/O, may allocate, throws KeyFileError).

#include <stdexcept>
#include <string>

#include "safety/heartbeat_wire.hpp"

namespace fsae::safety {

// The message names the path and what is wrong: "key file 'k': missing (No such file or
// directory)", "... is 31 bytes, expected 32", "... mode 0644 is readable or writable by group
// or others (chmod 600)", "... not a regular file".
class KeyFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

[[nodiscard]] LinkKey load_key_file(const std::string& path);

// Writes a new random key with mode 0600; refuses to overwrite an existing file.
void generate_key_file(const std::string& path);

}  // namespace fsae::safety
