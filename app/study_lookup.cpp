// Bare study names resolved against the installed share/hydroride/studies/.
#include "study_lookup.hpp"

#include <filesystem>
#include <string>
#include <system_error>

namespace hydroride::app {

namespace {

// <prefix>/share/hydroride/studies for the executable at <prefix>/bin/hydroride; empty when
// the executable's own path cannot be read.
std::filesystem::path installed_studies() {
  std::error_code error;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  return exe.parent_path().parent_path() / "share" / "hydroride" / "studies";
}

}  // namespace

CLI::Validator study_file() {
  return CLI::Validator(
      [](std::string& value) -> std::string {
        std::error_code error;
        const auto status = std::filesystem::status(value, error);
        if (std::filesystem::is_regular_file(status)) return {};
        if (std::filesystem::is_directory(status)) return value + ": a directory, not a file";
        const std::filesystem::path shipped = installed_studies();
        if (value.find('/') == std::string::npos && !shipped.empty()) {
          for (const std::string& name : {value, value + ".toml"}) {
            if (std::filesystem::is_regular_file(shipped / name)) {
              value = (shipped / name).string();
              return {};
            }
          }
        }
        return value + ": no such file" +
               (shipped.empty() ? std::string() : " (nor a shipped study of that name in " + shipped.string() + ")");
      },
      "FILE|SHIPPED STUDY");
}

}  // namespace hydroride::app
