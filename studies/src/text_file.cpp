#include "hydroride/studies/text_file.hpp"

#include <cstdint>
#include <fstream>
#include <system_error>

#include "hydroride/input_error.hpp"

namespace hydroride::studies {

std::string read_text_file(const std::filesystem::path& file, std::string_view expected, std::size_t max_bytes) {
  const std::string name = file.string();
  std::error_code error;
  const auto status = std::filesystem::status(file, error);
  if (error || !std::filesystem::exists(status)) throw InputError(name + ": cannot open the file");
  if (std::filesystem::is_directory(status))
    throw InputError(name + ": is a directory, expected " + std::string(expected));
  if (!std::filesystem::is_regular_file(status))
    throw InputError(name + ": is not a regular file (a device, FIFO or socket), expected " + std::string(expected));
  const auto size = std::filesystem::file_size(file, error);
  if (error) throw InputError(name + ": cannot read the file (" + error.message() + ")");
  if (size > max_bytes)
    throw InputError(name + ": " + std::to_string(size) + " bytes, more than the " + std::to_string(max_bytes) +
                     " bytes " + std::string(expected) + " may have");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(name + ": cannot open the file");
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (in.bad() || static_cast<std::uintmax_t>(in.gcount()) != size) throw InputError(name + ": cannot read the file");
  return text;
}

}  // namespace hydroride::studies
