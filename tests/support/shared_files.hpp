#pragma once
// Files of the team's shared folder (../shared beside the project, /work/shared on the team's
// machines), such as the real GPS capture: found wherever the clone sits, else empty.

#include <filesystem>
#include <string>

namespace fsae::test {

inline std::string shared_file(const std::string& relative) {
  for (const char* root : {"../shared/", "/work/shared/"}) {
    const std::string path = root + relative;
    if (std::filesystem::exists(path)) return path;
  }
  return {};
}

}  // namespace fsae::test
