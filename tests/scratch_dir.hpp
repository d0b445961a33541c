// A scratch directory of this test process, removed when the process ends. ctest runs
// the cases of one test program as parallel processes, which must not share files: one
// case rewriting a shared fixture while another reads it made the suite flaky.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

namespace fixtures {

inline std::filesystem::path scratch_dir(const std::string& name) {
  struct Remover {
    std::vector<std::filesystem::path> dirs;
    ~Remover() {
      for (const auto& dir : dirs) {
        std::error_code ignored;
        std::filesystem::remove_all(dir, ignored);
      }
    }
  };
  static Remover remover;
  const auto dir = std::filesystem::temp_directory_path() / (name + "." + std::to_string(::getpid()));
  remover.dirs.push_back(dir);
  return dir;
}

}  // namespace fixtures
