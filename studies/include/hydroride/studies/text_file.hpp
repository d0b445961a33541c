// The whole text of a file a parser reads (a study, a CSV table, a bench file, a run's
// records), with the one-line errors every reader gives the same way.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

namespace hydroride::studies {

// A data file (a CSV table, a bench log) is read whole into memory and parsed into
// columns of doubles (about the text's size again): 1 GiB of text is some 2 GiB of memory.
inline constexpr std::size_t kMaxTextFileBytes = std::size_t{1} << 30;

// Throws InputError "<file>: is a directory, expected <expected>", "<file>: is not a
// regular file ..." (a device such as /dev/zero, a FIFO, a socket: their reads need not
// end), "<file>: N bytes, more than the M bytes <expected> may have", "<file>: cannot
// open the file" (also when it does not exist) or "<file>: cannot read the file". The size is checked before a byte is
// read. Read in binary: a CRLF stays as written, for the parser to accept or name.
std::string read_text_file(const std::filesystem::path& file, std::string_view expected = "a file",
                           std::size_t max_bytes = kMaxTextFileBytes);

}  // namespace hydroride::studies
