// StudyDocument: a TOML study file merged with the files it includes and with command
// line overrides, remembering which file each value came from so an error can name it.
//
//   include = ["reference_truck.toml"]   # paths relative to the including file
//
// Included files are read first, in order; the including file's own values win, and
// `--set key=value` overrides win over everything. The include graph is resolved once:
// a file included from several places is read and parsed once, and a study may reach at
// most kMaxIncludedFiles files, kMaxIncludedBytes bytes and kMaxIncludeEdges include
// entries (input_limits.hpp), so a fan-out (each file including the next twice) costs
// its files, not 2^depth reads.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

namespace hydroride::studies {

class StudyDocument {
 public:
  // Reads `path` and everything it includes. Throws InputError naming the file.
  static StudyDocument from_file(const std::filesystem::path& path);
  // Parses TOML text; `name` stands for the file in messages, `base_dir` resolves includes.
  static StudyDocument from_string(std::string_view text, const std::string& name,
                                   const std::filesystem::path& base_dir = {});
  // The reference truck compiled into the binary.
  static StudyDocument embedded_reference_truck();

  // Merges `other` under this document's values (this document wins).
  void merge_under(const StudyDocument& other);
  // Applies "dotted.key=value"; the value is read as TOML (number, bool, string,
  // array), or as a bare string when it is not valid TOML.
  void apply_override(std::string_view assignment);

  const toml::table& root() const { return root_; }
  // The file that set `dotted_key` (or the nearest enclosing table), for messages.
  std::string origin(const std::string& dotted_key) const;
  const std::string& name() const { return name_; }

 private:
  struct IncludeGraph;
  static StudyDocument load(const std::filesystem::path& path, IncludeGraph& graph);
  static StudyDocument build(toml::table table, const std::string& name,
                             const std::filesystem::path& base_dir, IncludeGraph& graph);
  void record_origins(const toml::table& table, const std::string& prefix,
                      const std::string& file);
  toml::table root_;
  std::map<std::string, std::string> origins_;
  std::string name_;
};

}  // namespace hydroride::studies
