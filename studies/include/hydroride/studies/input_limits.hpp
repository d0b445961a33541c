// The bounds a study's text is held to before anything is parsed or allocated from it
// (docs/limits.md lists them with the options that raise the run budgets).
//
// toml++ reads a dotted key (`a.b.c = 1`, `[a.b.c]`) and nested arrays and inline tables
// by recursion, one stack frame or more per part: a key of ~50 000 parts overflows an
// 8 MB stack (a segfault, nothing on stderr), and a thread's smaller stack (a Python
// thread, an OpenMP worker) overflows sooner. So the text is scanned first, without
// recursion, and refused past limits far below what any study needs and far above it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace hydroride::studies {

// Parts of one key (`a.b.c` is 3); the deepest key of a shipped study has 4.
inline constexpr int kMaxKeyParts = 64;
// Arrays and inline tables inside one another (`[[[1]]]` is 3); a study needs 2.
inline constexpr int kMaxValueNesting = 32;
// Items of one array: a set's grid may list 100 000 values; a longer list (a scenario
// named 2 000 000 times) is refused before the parser makes a node of each.
inline constexpr int kMaxArrayItems = 100000;
// One study file, and everything one study includes (files and bytes): the include graph
// is read once, each file once however often it is included.
inline constexpr std::size_t kMaxStudyFileBytes = std::size_t{16} << 20;
inline constexpr int kMaxIncludedFiles = 64;
inline constexpr std::size_t kMaxIncludedBytes = std::size_t{64} << 20;
inline constexpr int kMaxIncludeEdges = 256;
// Names and strings echoed in an error line are cut to this many bytes.
inline constexpr std::size_t kMaxEchoedBytes = 80;

// Throws InputError "<name>:<line>: ..." when `text` has a key of more than kMaxKeyParts
// parts, values nested deeper than kMaxValueNesting or an array of more than
// kMaxArrayItems items. Strings and comments are skipped;
// anything else malformed is left to the parser. Linear in the text, no recursion.
void check_toml_shape(std::string_view text, const std::string& name);

// `text` as an error line may quote it: at most kMaxEchoedBytes bytes, control
// characters (a NUL, a newline) shown as '?', and "... (N bytes)" when cut.
std::string echoed(std::string_view text);

// Whether `name` (a study's, a controller's, a scenario's) can name a folder or file of a
// run's results under the output directory and nowhere else: 1..100 bytes, no '/' or
// '\\', no control character (a NUL), and not starting with '.' (no "..", no hidden file).
bool is_plain_name(std::string_view name);
inline constexpr const char* kPlainNameRule =
    "a plain name of 1..100 bytes: no '/', '\\' or control character, not starting with '.'";
// `name` made plain by replacing each character the rule refuses by '_' and cutting it to
// 100 bytes: for a file's stem, which a user did not choose as a name.
std::string plain_name(std::string_view name);

}  // namespace hydroride::studies
