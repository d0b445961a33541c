// The blocks of an OpenCRG header (see opencrg_header.hpp). A block opens with `$NAME` in
// column 1 and closes at the next line starting with `$`; a `$NAME` inside an open block
// is refused rather than taken as its close (the libraries disagree on that file). The
// options, modifiers and map-projection blocks are read past: hydroride applies its own
// rules at the borders and at missing cells (docs/model.md 4.4).
#include "opencrg_header.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/input_limits.hpp"

namespace hydroride::studies::crg {

namespace {

enum class Block { none, ct, road, ignored, file, kd };

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string upper(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// `text` in quotes, cut as error lines cut it.
std::string quoted(std::string_view text) {
  std::string out(1, '\'');
  out += echoed(text);
  out += '\'';
  return out;
}

// The whole of `text` as a finite number, or nothing.
std::optional<double> number(std::string_view text) {
  const std::string s(trimmed(text));
  if (s.empty()) return std::nullopt;
  char* end = nullptr;
  const double value = std::strtod(s.c_str(), &end);
  if (end != s.c_str() + s.size() || !std::isfinite(value)) return std::nullopt;
  return value;
}

class Reader {
 public:
  Reader(const std::string& text, const std::string& name) : text_(text), name_(name) {}
  Header read();

 private:
  bool next_line(std::string_view& line);
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line_) + ": " + what);
  }
  void open_block(const std::string& name);
  void road_line(std::string_view record);
  void kd_line(std::string_view record);
  void data_column(std::string_view definition);

  const std::string& text_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 0;
  Block block_ = Block::none;
  std::string block_name_;
  Header header_;
};

bool Reader::next_line(std::string_view& line) {
  if (pos_ >= text_.size()) return false;
  const std::size_t end = text_.find('\n', pos_);
  const std::size_t stop = end == std::string::npos ? text_.size() : end;
  line = std::string_view(text_).substr(pos_, stop - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = end == std::string::npos ? text_.size() : end + 1;
  ++line_;
  return true;
}

// The name of a `$NAME` line: up to a blank or a `!` comment; empty for a closing line.
std::string block_name(std::string_view line) {
  line.remove_prefix(1);
  const std::size_t end = line.find_first_of(" \t!");
  return upper(line.substr(0, end));
}

void Reader::open_block(const std::string& name) {
  if (block_ != Block::none)
    fail("$" + name + " inside the $" + block_name_ + " block (close $" + block_name_ +
         " first with a line starting with $)");
  block_name_ = name;
  if (name == "CT") block_ = Block::ct;
  else if (name == "ROAD_CRG") block_ = Block::road;
  else if (name == "KD_DEFINITION") block_ = Block::kd;
  else if (name == "ROAD_CRG_FILE") block_ = Block::file;
  else if (name == "ROAD_CRG_OPTS" || name == "ROAD_CRG_MODS" || name == "ROAD_CRG_MPRO") block_ = Block::ignored;
  else
    fail("unknown block $" + echoed(name) +
         " (expected $CT, $ROAD_CRG, $ROAD_CRG_OPTS, $ROAD_CRG_MODS, $ROAD_CRG_FILE, $ROAD_CRG_MPRO"
         " or $KD_Definition)");
}

void Reader::road_line(std::string_view record) {
  const std::size_t eq = record.find('=');
  if (eq == std::string_view::npos) fail(quoted(record) + " in $ROAD_CRG: expected KEY = value");
  const std::string key = upper(trimmed(record.substr(0, eq)));
  const auto value = number(record.substr(eq + 1));
  if (!value) fail(key + " = '" + echoed(trimmed(record.substr(eq + 1))) + "': expected a finite number");
  header_.road[key] = *value;
}

void Reader::data_column(std::string_view definition) {
  if (header_.columns.size() >= kMaxCrgColumns)
    fail("more than " + std::to_string(kMaxCrgColumns) + " data columns");
  const std::string name = lower(trimmed(definition.substr(0, definition.find(','))));
  Column column;
  if (name == "reference line phi") column.kind = ColumnKind::phi;
  else if (name == "reference line slope") column.kind = ColumnKind::slope;
  else if (name == "reference line banking") column.kind = ColumnKind::banking;
  else if (name == "reference line x" || name == "reference line y" || name == "reference line u")
    fail("D:" + name + ": a reference line given by its coordinates is not supported (give its heading, "
         "reference line phi)");
  else if (name.rfind("long section at v", 0) == 0) {
    const std::string_view rest = trimmed(std::string_view(name).substr(17));
    const auto v = rest.empty() || rest.front() != '=' ? std::nullopt : number(rest.substr(1));
    if (!v) fail("D:" + echoed(name) + ": expected 'long section at v = <offset>,m'");
    column = {ColumnKind::long_section, 0, *v, true};
  } else if (name.rfind("long section", 0) == 0) {
    const auto n = number(std::string_view(name).substr(12));
    if (!n || *n < 1 || *n > static_cast<double>(kMaxCrgColumns) || *n != std::floor(*n))
      fail("D:" + echoed(name) + ": expected 'long section N,m' with N = 1, 2, ...");
    column = {ColumnKind::long_section, static_cast<int>(*n), 0.0, false};
  }
  header_.columns.push_back(column);
}

void Reader::kd_line(std::string_view record) {
  const std::string prefix = upper(record.substr(0, 2));
  const std::string_view rest = record.substr(std::min<std::size_t>(2, record.size()));
  if (prefix == "#:") {
    const std::string format = upper(trimmed(rest));
    if (format == "LRFI") header_.format = CrgFormat::lrfi;
    else if (format == "LDFI") header_.format = CrgFormat::ldfi;
    else if (format == "KRBI") header_.format = CrgFormat::krbi;
    else if (format == "KDBI") header_.format = CrgFormat::kdbi;
    else fail("unknown data format #:" + echoed(format) + " (expected LRFI, LDFI, KRBI or KDBI)");
  } else if (prefix == "D:") {
    data_column(rest);
  } else if (prefix == "U:") {
    // reference line u,m,U0,DU: no column of its own, two numbers.
    std::vector<std::string_view> fields;
    for (std::size_t start = 0;;) {
      const std::size_t comma = rest.find(',', start);
      fields.push_back(rest.substr(start, comma == std::string_view::npos ? comma : comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    const auto u0 = fields.size() == 4 ? number(fields[2]) : std::nullopt;
    const auto du = fields.size() == 4 ? number(fields[3]) : std::nullopt;
    if (!u0 || !du) fail(quoted(record) + ": expected U:reference line u,m,<start>,<increment>");
    header_.virtual_u0_m = u0;
    header_.virtual_du_m = du;
  } else {
    fail(quoted(record) + " in $KD_Definition: expected #:<format>, D:<column> or U:<reference line>");
  }
}

Header Reader::read() {
  std::string_view line;
  if (!next_line(line) || upper(line.substr(0, 3)) != "$CT" || block_name(line) != "CT")
    fail("not an OpenCRG file: the first line must open the $CT block");
  block_ = Block::ct;
  block_name_ = "CT";
  while (next_line(line)) {
    if (!line.empty() && line.front() == '$') {
      if (line.size() >= 2 && line[1] == '$') {  // the separator, which also closes a block
        header_.data_offset = pos_;
        header_.data_line = line_;
        return header_;
      }
      const std::string name = block_name(line);
      if (name.empty()) block_ = Block::none;
      else open_block(name);
      continue;
    }
    if (block_ == Block::ct || block_ == Block::ignored) continue;
    const std::string_view record = trimmed(line.substr(0, line.find('!')));
    if (record.empty() || record.front() == '*') continue;
    switch (block_) {
      case Block::none: fail(quoted(record) + " outside a block");
      case Block::road: road_line(record); break;
      case Block::kd: kd_line(record); break;
      case Block::file:
        fail("$ROAD_CRG_FILE: a reference to another file is not supported (give the data in this file)");
      default: break;
    }
  }
  fail("cut file: the header ends without the separator line ($$$$...) before the data");
}

}  // namespace

Header read_header(const std::string& text, const std::string& name) { return Reader(text, name).read(); }

double road_value(const Header& header, const std::string& key, double fallback) {
  const auto it = header.road.find(key);
  return it == header.road.end() ? fallback : it->second;
}

}  // namespace hydroride::studies::crg
