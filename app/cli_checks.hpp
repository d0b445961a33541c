// What every command's options share: the check of an input file (one line naming it),
// the old spellings of renamed options (accepted with one deprecation line on stderr),
// the options of the strut commands (strut, fit, bench-data), and the default output
// directory runs/<command>/<name>/.
#pragma once

#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

namespace hydroride::app {

// An input file that must exist and not be a directory; CLI11 prefixes the option's name,
// so the user reads "hydroride: error: --truck: a.toml: no such file".
inline CLI::Validator existing_file() {
  return CLI::Validator(
      [](std::string& path) -> std::string {
        std::error_code error;
        const auto status = std::filesystem::status(path, error);
        if (!std::filesystem::exists(status)) return path + ": no such file";
        if (std::filesystem::is_directory(status)) return path + ": a directory, not a file";
        return {};
      },
      "FILE");
}

// The one line that says an old spelling still works but will go.
inline void warn_deprecated(const std::string& old_spelling, const std::string& new_spelling) {
  std::cerr << "hydroride: warning: " << old_spelling << " is deprecated, use " << new_spelling << "\n";
}

// `old_name` as a hidden spelling of `new_name`, storing into the same variable and
// warning once however often it is given.
template <typename T>
CLI::Option* add_deprecated_option(CLI::App* command, const std::string& old_name, const std::string& new_name,
                                   T& variable) {
  auto warned = std::make_shared<bool>(false);
  return command->add_option(old_name, variable, "deprecated: " + new_name)
      ->group("")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
      ->each([old_name, new_name, warned](const std::string&) {
        if (*warned) return;
        *warned = true;
        warn_deprecated(old_name, new_name);
      });
}

// --axle of the commands that work on one axle's strut: required, front or rear.
inline void add_axle_option(CLI::App* command, std::string& axle) {
  command->add_option("--axle", axle, "Which axle's strut: front or rear")
      ->required()
      ->check(CLI::IsMember({"front", "rear"}));
}

// --truck of fit and bench-data (a truck or strut file layered over the reference truck),
// with its old spelling --strut.
inline void add_strut_file_option(CLI::App* command, std::string& file) {
  command->add_option("--truck", file,
                      "Truck or strut file (TOML, layered over the embedded reference truck), as "
                      "strut --truck; default: the reference truck")
      ->check(existing_file());
  add_deprecated_option(command, "--strut", "--truck", file)->check(existing_file());
}

// DIR of a command: --out when given, else runs/<command>/<name> under the current
// directory, so only a command asked to by name writes into the committed results/.
inline std::filesystem::path output_directory(const std::string& out, const std::string& command,
                                              const std::string& name) {
  if (!out.empty()) return out;
  return std::filesystem::path("runs") / command / name;
}

}  // namespace hydroride::app
