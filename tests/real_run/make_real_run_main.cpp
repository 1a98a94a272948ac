// fsae_make_real_run FOLDER: the CTest fixture's setup (RealRun.Make): one real run directory
// under FOLDER for every test that requires `fsae_real_run` (real_run.hpp).
#include <cstdio>

#include "tests/real_run/real_run.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fputs("usage: fsae_make_real_run FOLDER\n", stderr);
    return 2;
  }
  const fsae::test::RealRun run = fsae::test::make_real_run(argv[1]);
  if (!run.error.empty()) {
    std::fprintf(stderr, "fsae_make_real_run: no run directory: %s\n", run.error.c_str());
    return 1;
  }
  std::printf("fsae_make_real_run: %s\n", run.run_dir.c_str());
  return 0;
}
