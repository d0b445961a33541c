// The whole text of a file a parser reads (a study, a CSV table, a bench file, a run's
// records), with the one-line errors every reader gives the same way.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace hydroride::studies {

// Throws InputError "<file>: is a directory, expected <expected>", "<file>: cannot open
// the file" or "<file>: cannot read the file". Read in binary: a CRLF stays as written,
// for the parser to accept or name.
std::string read_text_file(const std::filesystem::path& file, std::string_view expected = "a file");

}  // namespace hydroride::studies
