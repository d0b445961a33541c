// Measured road profiles as CSV (docs/model.md 4.3): columns x_m, z_left_m, z_right_m, with x
// strictly increasing at any spacing. Other columns are allowed and ignored.
#pragma once

#include <filesystem>

#include "hydroride/road.hpp"

namespace hydroride::studies {

// Reads the file and resamples it on a grid of spacing dx_m from its first x (linear
// interpolation). Throws InputError naming the file, the row and the column.
RoadProfile read_road_csv(const std::filesystem::path& path, double dx_m);

// Writes x_m,z_left_m,z_right_m, every sample, each number in its shortest exact form
// (reading it back gives the same doubles). Throws InputError if the file cannot be written.
void write_road_csv(const std::filesystem::path& path, const RoadProfile& profile);

}  // namespace hydroride::studies
