// The truck a damper fit or a synthetic bench run works on: a truck or strut file layered
// over the embedded reference truck (so a file with only [strut.front] will do), with
// `--set key=value` overrides applied, read and validated.
#pragma once

#include <string>
#include <vector>

#include "hydroride/studies/study_document.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride::optimize {

struct TruckSource {
  studies::StudyDocument document;  // the layered document, for writing a fitted truck back
  TruckParams truck;
  std::string name;                 // the file, or "<embedded reference truck>"
};

// `file` empty: the embedded reference truck alone. Throws InputError naming the file
// and key of a bad value.
TruckSource load_truck_source(const std::string& file, const std::vector<std::string>& overrides);

}  // namespace hydroride::optimize
