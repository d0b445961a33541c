#include "hydroride/studies/study_document.hpp"

#include <algorithm>
#include <system_error>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/input_limits.hpp"
#include "hydroride/studies/text_file.hpp"

namespace hydroride::studies {

extern const std::string_view kReferenceTruckToml;

namespace {

// Deep merge: values of `top` replace those of `bottom`; tables merge key by key.
void merge_into(toml::table& bottom, const toml::table& top) {
  for (const auto& [key, node] : top) {
    auto* existing = bottom.get(key);
    if (existing && existing->is_table() && node.is_table()) {
      merge_into(*existing->as_table(), *node.as_table());
    } else {
      bottom.insert_or_assign(key, node);
    }
  }
}

toml::table parse_text(std::string_view text, const std::string& name) {
  check_toml_shape(text, name);  // before the parser's recursion can overflow the stack
  try {
    return toml::parse(text, name);
  } catch (const toml::parse_error& error) {
    const auto& where = error.source().begin;
    throw InputError(name + ":" + std::to_string(where.line) + ":" +
                     std::to_string(where.column) + ": not valid TOML: " +
                     std::string(error.description()));
  }
}

std::vector<std::string> include_list(const toml::table& table, const std::string& name) {
  std::vector<std::string> files;
  const auto* include = table.get("include");
  if (!include) return files;
  if (const auto* single = include->as_string()) {
    files.push_back(single->get());
  } else if (const auto* array = include->as_array()) {
    for (const auto& item : *array) {
      if (!item.is_string()) throw InputError(name + ": include: expected file names (strings)");
      files.push_back(*item.value<std::string>());
    }
  } else {
    throw InputError(name + ": include: expected a file name or a list of file names");
  }
  return files;
}

}  // namespace

// The files open (for cycles) and those read (each once), with the graph's totals.
struct StudyDocument::IncludeGraph {
  std::vector<std::filesystem::path> open;
  std::map<std::filesystem::path, StudyDocument> read;
  std::size_t bytes = 0;
  int edges = 0;
};

StudyDocument StudyDocument::build(toml::table table, const std::string& name,
                                   const std::filesystem::path& base_dir, IncludeGraph& graph) {
  StudyDocument included;
  for (const auto& file : include_list(table, name)) {
    if (++graph.edges > kMaxIncludeEdges)
      throw InputError(name + ": include: more than " + std::to_string(kMaxIncludeEdges) +
                       " include entries in the study's include graph");
    StudyDocument next = load(base_dir / file, graph);
    next.merge_under(included);  // a later include wins over an earlier one
    included = std::move(next);
  }
  table.erase("include");
  StudyDocument document;
  document.name_ = name;
  document.root_ = std::move(table);
  document.record_origins(document.root_, "", name);
  document.merge_under(included);
  return document;
}

StudyDocument StudyDocument::load(const std::filesystem::path& path, IncludeGraph& graph) {
  const std::string name = path.string();
  std::error_code ignored;
  const auto canonical = std::filesystem::weakly_canonical(path, ignored);
  for (const auto& open : graph.open) {
    if (open == canonical) throw InputError(name + ": includes itself (include cycle)");
  }
  if (const auto done = graph.read.find(canonical); done != graph.read.end()) return done->second;
  if (static_cast<int>(graph.read.size()) >= kMaxIncludedFiles)
    throw InputError(name + ": the study includes more than " + std::to_string(kMaxIncludedFiles) + " files");
  const std::string text = read_text_file(path, "a study file (TOML)", kMaxStudyFileBytes);
  graph.bytes += text.size();
  if (graph.bytes > kMaxIncludedBytes)
    throw InputError(name + ": the study and its includes exceed " + std::to_string(kMaxIncludedBytes) + " bytes");
  graph.open.push_back(canonical);
  StudyDocument document = build(parse_text(text, name), name, path.parent_path(), graph);
  graph.open.pop_back();
  graph.read.emplace(canonical, document);
  return document;
}

StudyDocument StudyDocument::from_file(const std::filesystem::path& path) {
  IncludeGraph graph;
  return load(path, graph);
}

StudyDocument StudyDocument::from_string(std::string_view text, const std::string& name,
                                         const std::filesystem::path& base_dir) {
  IncludeGraph graph;
  return build(parse_text(text, name), name, base_dir, graph);
}

StudyDocument StudyDocument::embedded_reference_truck() {
  return from_string(kReferenceTruckToml, "<embedded reference truck>");
}

void StudyDocument::merge_under(const StudyDocument& other) {
  toml::table merged = other.root_;
  merge_into(merged, root_);
  root_ = std::move(merged);
  for (const auto& [key, file] : other.origins_) origins_.emplace(key, file);  // ours win
  if (name_.empty()) name_ = other.name_;
}

void StudyDocument::apply_override(std::string_view assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0)
    throw InputError("--set " + echoed(assignment) + ": expected key=value");
  const std::string key(assignment.substr(0, eq));
  const std::string value(assignment.substr(eq + 1));
  // The same bounds as a file's (the tables made below, and the parser, recurse on them).
  if (std::count(key.begin(), key.end(), '.') >= kMaxKeyParts)
    throw InputError("--set " + echoed(key) + ": a key of more than " + std::to_string(kMaxKeyParts) +
                     " dotted parts (at most " + std::to_string(kMaxKeyParts) + ")");
  check_toml_shape("v = " + value, "--set " + echoed(key));
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    parsed.insert_or_assign("v", value);  // a bare word: take it as a string
  }
  toml::table* table = &root_;
  std::string::size_type start = 0;
  for (;;) {
    const auto dot = key.find('.', start);
    const std::string part =
        key.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    if (part.empty()) throw InputError("--set " + echoed(key) + ": empty part in the key");
    if (dot == std::string::npos) {
      if (const auto* existing = table->get(part); existing && existing->is_table())
        throw InputError("--set " + echoed(key) + ": is a table, not a value");
      table->insert_or_assign(part, *parsed.get("v"));
      break;
    }
    auto* next = table->get(part);
    if (!next) next = &table->insert_or_assign(part, toml::table{}).first->second;
    if (!next->is_table())
      throw InputError("--set " + echoed(key) + ": " + echoed(key.substr(0, dot)) + " is a value, not a table");
    table = next->as_table();
    start = dot + 1;
  }
  origins_[key] = "--set";
}

std::string StudyDocument::origin(const std::string& dotted_key) const {
  std::string key = dotted_key;
  for (;;) {
    if (auto it = origins_.find(key); it != origins_.end()) return it->second;
    const auto dot = key.rfind('.');
    if (dot == std::string::npos) return name_;
    key.resize(dot);
  }
}

void StudyDocument::record_origins(const toml::table& table, const std::string& prefix,
                                   const std::string& file) {
  for (const auto& [key, node] : table) {
    const std::string path =
        prefix.empty() ? std::string(key.str()) : prefix + "." + std::string(key.str());
    if (const auto* sub = node.as_table()) {
      record_origins(*sub, path, file);
    } else {
      origins_[path] = file;
    }
  }
}

}  // namespace hydroride::studies
