// The shape check of a TOML text before it is parsed (input_limits.hpp).
#include "hydroride/studies/input_limits.hpp"

#include <vector>

#include "hydroride/input_error.hpp"

namespace hydroride::studies {

namespace {

// A scan of the text as TOML's lexer would see it: strings and comments skipped, keys
// (at a line's start, in a [header], after `{` or `,` in an inline table) apart from
// values, brackets counted. The scanner only needs to count what the parser would
// recurse on; it does not validate.
class ShapeScan {
 public:
  ShapeScan(std::string_view text, const std::string& name) : text_(text), name_(name) {}

  void run() {
    start_key();
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '#') {
        skip_comment();
      } else if (c == '"' || c == '\'') {
        skip_string(c);
        ++key_chars_;
      } else if (c == '\n') {
        ++line_;
        ++at_;
        if (nesting_.empty()) start_key();  // a new line outside a value starts a key
      } else if (in_key_) {
        key_char(c);
      } else {
        value_char(c);
      }
    }
  }

 private:
  void start_key() {
    in_key_ = true;
    parts_ = 1;
    key_chars_ = 0;
  }

  void key_char(char c) {
    ++at_;
    if (c == '.') {
      if (++parts_ > kMaxKeyParts)
        fail("a key of more than " + std::to_string(kMaxKeyParts) + " dotted parts (at most " +
             std::to_string(kMaxKeyParts) + ")");
    } else if (c == '=') {
      in_key_ = false;
    } else if (c == '[' && nesting_.empty() && key_chars_ == 0) {
      // a [table] or [[array]] header: its key follows
    } else if (c == ']' && nesting_.empty()) {
      in_key_ = false;  // the header's end; the rest of the line is a comment or nothing
    } else if (c == '}' && !nesting_.empty()) {
      pop();  // an empty inline table, or a trailing comma
      in_key_ = false;
    } else if (c != ' ' && c != '\t' && c != '\r') {
      ++key_chars_;
    }
  }

  void value_char(char c) {
    ++at_;
    if (c == '[' || c == '{') {
      nesting_.push_back(c);
      items_.push_back(1);
      if (static_cast<int>(nesting_.size()) > kMaxValueNesting)
        fail("arrays or inline tables nested more than " + std::to_string(kMaxValueNesting) + " deep (at most " +
             std::to_string(kMaxValueNesting) + ")");
      if (c == '{') start_key();
    } else if (c == ']' || c == '}') {
      pop();
    } else if (c == ',' && !nesting_.empty() && nesting_.back() == '{') {
      start_key();
    } else if (c == ',' && !nesting_.empty() && ++items_.back() > kMaxArrayItems) {
      fail("an array of more than " + std::to_string(kMaxArrayItems) + " items (at most " +
           std::to_string(kMaxArrayItems) + ")");
    }
  }

  void pop() {
    if (nesting_.empty()) return;
    nesting_.pop_back();
    items_.pop_back();
  }

  void skip_comment() {
    while (at_ < text_.size() && text_[at_] != '\n') ++at_;
  }

  // A basic ("...", with escapes) or literal ('...') string, single- or multi-line.
  void skip_string(char quote) {
    const bool multi = text_.compare(at_, 3, std::string(3, quote)) == 0;
    at_ += multi ? 3 : 1;
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '\\' && quote == '"') {
        at_ += 2;
        continue;
      }
      if (c == '\n') {
        ++line_;
        if (!multi) return;  // an unterminated string: the parser names it
      }
      if (c == quote && (!multi || text_.compare(at_, 3, std::string(3, quote)) == 0)) {
        at_ += multi ? 3 : 1;
        // A multi-line string may end in up to two more quotes of its content.
        while (multi && at_ < text_.size() && text_[at_] == quote) ++at_;
        return;
      }
      ++at_;
    }
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line_) + ": " + what);
  }

  std::string_view text_;
  const std::string& name_;
  std::size_t at_ = 0;
  int line_ = 1;
  bool in_key_ = true;
  int parts_ = 1;
  int key_chars_ = 0;
  std::vector<char> nesting_;  // '[' or '{' of the open values
  std::vector<int> items_;     // the items each has so far
};

}  // namespace

void check_toml_shape(std::string_view text, const std::string& name) { ShapeScan(text, name).run(); }

std::string echoed(std::string_view text) {
  std::string out(text.substr(0, kMaxEchoedBytes));
  for (char& c : out) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  if (text.size() > kMaxEchoedBytes) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

namespace {

constexpr std::size_t kMaxNameBytes = 100;

bool refused_character(char c) { return c == '/' || c == '\\' || static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }

}  // namespace

bool is_plain_name(std::string_view name) {
  if (name.empty() || name.size() > kMaxNameBytes || name.front() == '.') return false;
  for (const char c : name) {
    if (refused_character(c)) return false;
  }
  return true;
}

std::string plain_name(std::string_view name) {
  std::string out(name.substr(0, kMaxNameBytes));
  for (char& c : out) {
    if (refused_character(c)) c = '_';
  }
  if (out.empty()) return "study";
  if (out.front() == '.') out.front() = '_';
  return out;
}

}  // namespace hydroride::studies
