#include "hydroride/studies/text_file.hpp"

#include <fstream>
#include <sstream>
#include <system_error>

#include "hydroride/input_error.hpp"

namespace hydroride::studies {

std::string read_text_file(const std::filesystem::path& file, std::string_view expected) {
  const std::string name = file.string();
  std::error_code ignored;
  if (std::filesystem::is_directory(file, ignored))
    throw InputError(name + ": is a directory, expected " + std::string(expected));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(name + ": cannot read the file");
  return text.str();
}

}  // namespace hydroride::studies
