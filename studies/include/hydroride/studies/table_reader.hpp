// TableReader: typed, validated access to one table of a StudyDocument.
//
// Every getter names the full dotted key and its file in the error it throws, and the
// reader remembers which keys were read, so `finish()` can reject unknown (misspelt)
// keys instead of silently ignoring them.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hydroride/enum_names.hpp"
#include "hydroride/studies/study_document.hpp"

namespace hydroride::studies {

class TableReader {
 public:
  TableReader(const StudyDocument& document, const toml::table& table, std::string path);

  // The document's root table.
  static TableReader root(const StudyDocument& document);

  bool has(std::string_view key) const;
  std::vector<std::string> keys() const;
  std::string key_path(std::string_view key) const;

  // Numbers (TOML integers are accepted where a float is expected).
  double number(std::string_view key);
  double number_or(std::string_view key, double fallback);
  // Checked numbers: `> 0`, `>= 0`, within [lo, hi].
  double positive(std::string_view key);
  double positive_or(std::string_view key, double fallback);
  double non_negative_or(std::string_view key, double fallback);
  double in_range(std::string_view key, double lo, double hi);
  double in_range_or(std::string_view key, double lo, double hi, double fallback);
  std::int64_t integer_or(std::string_view key, std::int64_t fallback, std::int64_t lo,
                          std::int64_t hi);
  bool boolean_or(std::string_view key, bool fallback);
  std::string string(std::string_view key);
  std::string string_or(std::string_view key, std::string_view fallback);
  // A string that must be one of `choices`.
  std::string choice_or(std::string_view key, std::initializer_list<std::string_view> choices,
                        std::string_view fallback);
  std::string choice_or(std::string_view key, std::span<const std::string_view> choices, std::string_view fallback);
  // An enum by its name among `names`.
  template <class Enum, std::size_t N>
  Enum enum_or(std::string_view key, const EnumNames<Enum, N>& names, Enum fallback) {
    return *names.parse(choice_or(key, std::span<const std::string_view>(names.names), names.name(fallback)));
  }
  std::vector<double> number_array(std::string_view key);

  // A sub-table; `required` throws when it is absent.
  TableReader table(std::string_view key);
  std::optional<TableReader> optional_table(std::string_view key);

  // The raw node of a key (nullptr when absent), for shapes the getters do not cover.
  const toml::node* node(std::string_view key) const { return find(key); }

  // Marks a key as handled by someone else (so finish() does not reject it).
  void skip(std::string_view key);
  // Throws on the first key that no getter read.
  void finish() const;

  // Throws InputError "<file>: <key> = <value>: <expectation>".
  [[noreturn]] void fail(std::string_view key, std::string_view expectation) const;
  [[noreturn]] void fail_table(std::string_view expectation) const;

 private:
  const toml::node* find(std::string_view key) const;
  std::string value_text(std::string_view key) const;

  const StudyDocument* document_;
  const toml::table* table_;
  std::string path_;
  std::set<std::string, std::less<>> used_;
};

}  // namespace hydroride::studies
