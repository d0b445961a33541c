// Loading the truck of a damper fit (damper_fit_truck.hpp): the same layering as a study,
// so a fitted strut file and a study read their struts alike.
#include "hydroride/optimize/fit/damper_fit_truck.hpp"

#include "hydroride/studies/truck_loader.hpp"

namespace hydroride::optimize {

TruckSource load_truck_source(const std::string& file, const std::vector<std::string>& overrides) {
  studies::StudyDocument document = studies::StudyDocument::embedded_reference_truck();
  if (!file.empty()) {
    studies::StudyDocument layered = studies::StudyDocument::from_file(file);
    layered.merge_under(document);
    document = std::move(layered);
  }
  for (const auto& assignment : overrides) document.apply_override(assignment);
  TruckParams truck = studies::read_truck(document);
  return {std::move(document), std::move(truck), file.empty() ? "<embedded reference truck>" : file};
}

}  // namespace hydroride::optimize
