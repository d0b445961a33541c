// Placeholder until the strut loader is written.
#include "hydroride/studies/truck_loader.hpp"
namespace hydroride::studies {
StrutParams read_strut_params(TableReader& table) {
  for (const auto& key : table.keys()) table.skip(key);
  return {};
}
}  // namespace hydroride::studies
