// Measured road profiles from CSV and generated ones to CSV (see road_csv.hpp).
#include "hydroride/studies/road_csv.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

#include "hydroride/input_error.hpp"
#include "hydroride/studies/atomic_file.hpp"
#include "hydroride/studies/csv_table.hpp"

namespace hydroride::studies {

namespace {

std::string number_text(double value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

}  // namespace

RoadProfile read_road_csv(const std::filesystem::path& path, double dx_m) {
  if (!(std::isfinite(dx_m) && dx_m > 0.0)) {
    throw InputError(path.string() + ": resampling dx_m = " + number_text(dx_m) + ": must be > 0");
  }
  CsvOptions options;
  options.required_columns = {"x_m", "z_left_m", "z_right_m"};
  options.parse_other_columns = false;
  const CsvTable table = read_csv_table(path, options);
  const auto& x = table.column("x_m");
  if (table.rows() < 2) {
    throw InputError(table.source + ": 1 data row; a road profile needs at least 2");
  }
  for (std::size_t r = 1; r < x.size(); ++r) {
    if (!(x[r] > x[r - 1])) {
      throw InputError(table.cell_message(
          r, "x_m",
          number_text(x[r]) + " is not greater than " + number_text(x[r - 1]) + " on row " +
              std::to_string(table.line_numbers[r - 1]) + " (x must be strictly increasing)"));
    }
  }
  if ((x.back() - x.front()) / dx_m > 1e9) {
    throw InputError(table.source + ": resampling dx_m = " + number_text(dx_m) + " over " +
                     number_text(x.back() - x.front()) + " m: more than 1e9 samples");
  }
  return resample_profile(x, table.column("z_left_m"), table.column("z_right_m"), dx_m);
}

void write_road_csv(const std::filesystem::path& path, const RoadProfile& profile) {
  AtomicFile out(path);
  std::string text = "x_m,z_left_m,z_right_m\n";
  for (std::size_t k = 0; k < profile.z_left_m.size(); ++k) {
    const double x_m = profile.x_start_m + static_cast<double>(k) * profile.dx_m;
    text += number_text(x_m) + ',' + number_text(profile.z_left_m[k]) + ',' +
            number_text(profile.z_right_m[k]) + '\n';
    if (text.size() >= (1u << 20)) {  // a long road: a megabyte at a time, not all at once
      out.stream() << text;
      text.clear();
    }
  }
  out.stream() << text;
  out.commit();
}

}  // namespace hydroride::studies
