#include "hydroride/studies/table_reader.hpp"

#include <cmath>
#include <sstream>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/input_limits.hpp"

namespace hydroride::studies {

namespace {

std::string format_number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

std::string describe(const toml::node& node) {
  if (const auto* s = node.as_string()) return "\"" + s->get() + "\"";
  if (const auto* i = node.as_integer()) return std::to_string(i->get());
  if (const auto* f = node.as_floating_point()) return format_number(f->get());
  if (const auto* b = node.as_boolean()) return b->get() ? "true" : "false";
  if (node.is_table()) return "(a table)";
  if (node.is_array()) return "(an array)";
  return "(a date or time)";
}

}  // namespace

TableReader::TableReader(const StudyDocument& document, const toml::table& table, std::string path)
    : document_(&document), table_(&table), path_(std::move(path)) {}

TableReader TableReader::root(const StudyDocument& document) {
  return TableReader(document, document.root(), "");
}

bool TableReader::has(std::string_view key) const { return find(key) != nullptr; }

std::vector<std::string> TableReader::keys() const {
  std::vector<std::string> out;
  for (const auto& [key, node] : *table_) out.emplace_back(key.str());
  return out;
}

std::string TableReader::key_path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

const toml::node* TableReader::find(std::string_view key) const { return table_->get(key); }

std::string TableReader::value_text(std::string_view key) const {
  const auto* node = find(key);
  return node ? describe(*node) : "(missing)";
}

void TableReader::fail(std::string_view key, std::string_view expectation) const {
  const std::string full = key_path(key);
  const auto* node = find(key);
  // The key and value cut (a 50 MB name must not become a 50 MB error line).
  std::string message = document_->origin(full) + ": " + echoed(full);
  if (node) message += " = " + echoed(describe(*node));
  message += ": " + std::string(expectation);
  throw InputError(message);
}

void TableReader::fail_table(std::string_view expectation) const {
  throw InputError(document_->origin(path_) + ": [" + echoed(path_) + "]: " + std::string(expectation));
}

double TableReader::number(std::string_view key) {
  used_.emplace(key);
  const auto* node = find(key);
  if (!node) fail(key, "missing (a number is required)");
  double value = 0.0;
  if (const auto* f = node->as_floating_point()) {
    value = f->get();
  } else if (const auto* i = node->as_integer()) {
    value = static_cast<double>(i->get());
  } else {
    fail(key, "expected a number");
  }
  if (!std::isfinite(value)) fail(key, "expected a finite number");
  return value;
}

double TableReader::number_or(std::string_view key, double fallback) {
  used_.emplace(key);
  return has(key) ? number(key) : fallback;
}

double TableReader::positive(std::string_view key) {
  const double value = number(key);
  if (!(value > 0.0)) fail(key, "must be > 0");
  return value;
}

double TableReader::positive_or(std::string_view key, double fallback) {
  used_.emplace(key);
  return has(key) ? positive(key) : fallback;
}

double TableReader::non_negative_or(std::string_view key, double fallback) {
  used_.emplace(key);
  if (!has(key)) return fallback;
  const double value = number(key);
  if (value < 0.0) fail(key, "must be >= 0");
  return value;
}

double TableReader::in_range(std::string_view key, double lo, double hi) {
  const double value = number(key);
  if (value < lo || value > hi)
    fail(key, "must be within [" + format_number(lo) + ", " + format_number(hi) + "]");
  return value;
}

double TableReader::in_range_or(std::string_view key, double lo, double hi, double fallback) {
  used_.emplace(key);
  return has(key) ? in_range(key, lo, hi) : fallback;
}

std::int64_t TableReader::integer_or(std::string_view key, std::int64_t fallback, std::int64_t lo,
                                     std::int64_t hi) {
  used_.emplace(key);
  const auto* node = find(key);
  if (!node) return fallback;
  const auto* i = node->as_integer();
  if (!i) fail(key, "expected an integer");
  if (i->get() < lo || i->get() > hi)
    fail(key, "must be an integer within [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return i->get();
}

bool TableReader::boolean_or(std::string_view key, bool fallback) {
  used_.emplace(key);
  const auto* node = find(key);
  if (!node) return fallback;
  const auto* b = node->as_boolean();
  if (!b) fail(key, "expected true or false");
  return b->get();
}

std::string TableReader::string(std::string_view key) {
  used_.emplace(key);
  const auto* node = find(key);
  if (!node) fail(key, "missing (a string is required)");
  const auto* s = node->as_string();
  if (!s) fail(key, "expected a string");
  return s->get();
}

std::string TableReader::string_or(std::string_view key, std::string_view fallback) {
  used_.emplace(key);
  return has(key) ? string(key) : std::string(fallback);
}

std::string TableReader::choice_or(std::string_view key,
                                   std::initializer_list<std::string_view> choices,
                                   std::string_view fallback) {
  return choice_or(key, std::span<const std::string_view>(choices.begin(), choices.size()), fallback);
}

std::string TableReader::choice_or(std::string_view key, std::span<const std::string_view> choices,
                                   std::string_view fallback) {
  const std::string value = string_or(key, fallback);
  std::string allowed;
  for (const auto choice : choices) {
    if (value == choice) return value;
    allowed += (allowed.empty() ? "" : ", ") + std::string(choice);
  }
  fail(key, "expected one of: " + allowed);
}

std::vector<double> TableReader::number_array(std::string_view key) {
  used_.emplace(key);
  const auto* node = find(key);
  if (!node) fail(key, "missing (a list of numbers is required)");
  const auto* array = node->as_array();
  if (!array) fail(key, "expected a list of numbers");
  std::vector<double> values;
  for (const auto& item : *array) {
    if (const auto* f = item.as_floating_point()) {
      values.push_back(f->get());
    } else if (const auto* i = item.as_integer()) {
      values.push_back(static_cast<double>(i->get()));
    } else {
      fail(key, "expected a list of numbers");
    }
    if (!std::isfinite(values.back())) fail(key, "expected finite numbers");
  }
  return values;
}

TableReader TableReader::table(std::string_view key) {
  auto sub = optional_table(key);
  if (!sub) fail(key, "missing (a table is required)");
  return *sub;
}

std::optional<TableReader> TableReader::optional_table(std::string_view key) {
  used_.emplace(key);
  const auto* node = find(key);
  if (!node) return std::nullopt;
  const auto* sub = node->as_table();
  if (!sub) fail(key, "expected a table");
  return TableReader(*document_, *sub, key_path(key));
}

void TableReader::skip(std::string_view key) { used_.emplace(key); }

void TableReader::finish() const {
  for (const auto& [key, node] : *table_) {
    if (!used_.count(key.str())) {
      std::string known;
      for (const auto& k : used_) known += (known.empty() ? "" : ", ") + k;
      fail(key.str(), "unknown key" + (known.empty() ? std::string() : " (known here: " + known + ")"));
    }
  }
}

}  // namespace hydroride::studies
