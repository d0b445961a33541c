// Reads a truck ([truck] and [strut.front], [strut.rear]) from a study document.
#pragma once

#include "hydroride/studies/study_document.hpp"
#include "hydroride/studies/table_reader.hpp"
#include "hydroride/vehicle.hpp"

namespace hydroride::studies {

// Reads and validates the truck and both struts; unknown keys are errors.
TruckParams read_truck(const StudyDocument& document);
// Reads one strut table (strut.front or strut.rear); defined in strut_loader.cpp.
StrutParams read_strut_params(TableReader& table);

}  // namespace hydroride::studies
